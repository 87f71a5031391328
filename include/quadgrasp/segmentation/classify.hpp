// Classification of a finished cluster: what the surface is reported as, decided once.
//
// The clustering (segment.hpp, merge_policy.hpp) only knows "plane" or "quadric" per merge.
// A cluster is then reported as:
//   - a plane when the clustering merged it as one, or when its least-squares plane fits within
//     the tolerance whatever its last merge fitted (Occam: a flat-ish scanned face must not
//     come out as a flat hyperboloid);
//   - otherwise its normal-constrained quadric, in canonical form (canonical.hpp), except
//   - an elliptic cylinder along the quadric's flattest axis when that cylinder nearly ties
//     (SegmentationOptions::cylinder_*: within a factor of the quadric's RMS, within a fraction
//     of the tolerance, or within the tolerance for a long ellipsoid or hyperboloid of one
//     sheet), and
//   - a plane when the chosen quadric is nearly flat (SegmentationOptions::flat_*: plane RMS
//     within a small multiple of the tolerance, little bending and sagitta, face normals
//     agreeing with the plane's).
// Refinement (refine.hpp) and the error measurement follow in the description; they do not
// change the type.
//
// Inputs: the mesh, the cluster's faces and moments (normalised frame), whether its last merge
// was a quadric, the options (metres). Output: a Classification (object frame, metres).
#pragma once

#include <vector>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/segmentation/canonical.hpp"
#include "quadgrasp/segmentation/fit.hpp"
#include "quadgrasp/segmentation/segment.hpp"

namespace quadgrasp::segmentation {

struct Classification {
  bool plane = true;         ///< report the least-squares plane (fit_plane)
  Quadric quadric;           ///< else: the quadric (or cylinder) fit, object frame
  CanonicalForm form;        ///< else: its canonical form (form.type is the surface type)
  bool nearly_flat = false;  ///< a plane because the quadric was nearly flat
};

Classification classify_surface(const TriangleMesh& mesh, const std::vector<int>& faces,
                                const QuadricMoments& moments, const FitFrame& frame,
                                bool merged_as_quadric, const SegmentationOptions& options);

}  // namespace quadgrasp::segmentation
