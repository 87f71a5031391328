#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

std::string to_string(SurfaceType type) {
  switch (type) {
    case SurfaceType::kPlane:
      return "plane";
    case SurfaceType::kEllipsoid:
      return "ellipsoid";
    case SurfaceType::kEllipticCylinder:
      return "elliptic_cylinder";
    case SurfaceType::kHyperboloidOneSheet:
      return "hyperboloid_one_sheet";
    case SurfaceType::kHyperboloidTwoSheets:
      return "hyperboloid_two_sheets";
    case SurfaceType::kCone:
      return "cone";
    case SurfaceType::kEllipticParaboloid:
      return "elliptic_paraboloid";
    case SurfaceType::kHyperbolicParaboloid:
      return "hyperbolic_paraboloid";
    case SurfaceType::kParabolicCylinder:
      return "parabolic_cylinder";
    case SurfaceType::kHyperbolicCylinder:
      return "hyperbolic_cylinder";
    case SurfaceType::kDegenerate:
      return "degenerate";
  }
  return "degenerate";
}

bool is_graspable(SurfaceType type) {
  return type == SurfaceType::kPlane || type == SurfaceType::kEllipsoid ||
         type == SurfaceType::kEllipticCylinder || type == SurfaceType::kHyperboloidOneSheet;
}

}  // namespace quadgrasp
