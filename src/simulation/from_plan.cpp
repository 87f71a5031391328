#include "quadgrasp/simulation/from_plan.hpp"

namespace quadgrasp {

std::vector<GraspPose> grasp_poses(const Plan& plan, int top) {
  std::vector<GraspPose> out;
  for (const PlannedGrasp& g : plan.grasps) {
    if (static_cast<int>(out.size()) >= top) break;
    if (!g.candidate.feasible()) continue;
    GraspPose pose;
    pose.rank = g.rank;
    pose.tcp = g.candidate.tcp;
    // The pads meet the mesh at the closing width (screening), which is what the hand closes to.
    pose.width = g.candidate.hand_opening();
    if (g.rating) {
      for (const RatedContact& c : g.rating->contacts)
        pose.torsion_radius[static_cast<size_t>(pad_side(pose.tcp, c.position))] =
            c.pressure.torsion_radius;
    }
    out.push_back(pose);
  }
  return out;
}

}  // namespace quadgrasp
