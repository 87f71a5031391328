#include "quadgrasp/output/scene_glb.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "quadgrasp/mesh/primitives.hpp"
#include "quadgrasp/output/mesh_export.hpp"
#include "quadgrasp/output/segmentation_json.hpp"

namespace quadgrasp {
namespace {

// Colours (RGB in [0, 1]) of the best grasp's gripper, blended toward grey for the others.
const Eigen::Vector3f kBestPad(0.1f, 0.8f, 0.2f);
const Eigen::Vector3f kBestBody(0.55f, 0.9f, 0.6f);
const Eigen::Vector3f kGrey(0.6f, 0.6f, 0.6f);

void append(PlanScene& scene, const TriangleMesh& part, const Eigen::Isometry3d& pose,
            const Eigen::Vector3f& color) {
  const int base = scene.mesh.vertex_count();
  for (const Eigen::Vector3d& v : part.vertices) scene.mesh.vertices.push_back(pose * v);
  for (const Eigen::Vector3i& f : part.faces) {
    scene.mesh.faces.push_back(f + Eigen::Vector3i::Constant(base));
    scene.face_colors.push_back(color);
  }
}

}  // namespace

PlanScene plan_scene(const TriangleMesh& mesh, const Plan& plan, const Gripper& gripper, int top) {
  PlanScene scene;
  const std::vector<Rgb> colors = surface_colors(plan.segmentation);
  scene.mesh = mesh;
  scene.face_colors.reserve(static_cast<size_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f) {
    const int s = plan.segmentation.face_surface[static_cast<size_t>(f)];
    const Rgb c = s >= 0 && s < static_cast<int>(colors.size()) ? colors[static_cast<size_t>(s)]
                                                                : Rgb{128, 128, 128};
    scene.face_colors.emplace_back(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f);
  }
  int drawn = 0;
  for (const PlannedGrasp& g : plan.grasps) {
    if (drawn >= top) break;
    if (!g.candidate.feasible()) continue;
    const float fade = top > 1 ? static_cast<float>(drawn) / static_cast<float>(top) : 0.0f;
    for (const GripperBox& box : gripper_boxes(gripper, g.candidate.hand_opening())) {
      const bool pad = box.part.rfind("pad", 0) == 0;
      const Eigen::Vector3f c = (1.0f - fade) * (pad ? kBestPad : kBestBody) + fade * kGrey;
      append(scene, make_box(2.0 * box.half_extents, kSceneBoxSubdivisions),
             g.candidate.tcp * box.pose, c);
    }
    ++drawn;
  }
  scene.gripper_poses = drawn;
  return scene;
}

void write_plan_scene(const std::string& path, const TriangleMesh& mesh, const Plan& plan,
                      const Gripper& gripper, int top) {
  const PlanScene scene = plan_scene(mesh, plan, gripper, top);
  export_mesh(scene.mesh, path, MeshFormat::kGlb, scene.face_colors);
}

}  // namespace quadgrasp
