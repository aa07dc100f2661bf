// The Dexter scenario's skills (Sec. 3.2): a pan/tilt camera head and an arm with a parallel
// gripper, acting on objects with hue features (the mallet's red handle and wooden head).
//   TRACK-<hue>  servo the head so the hue's largest blob sits at the image centre: an image
//                centroid potential over (pan, tilt) with J from the intrinsics (Eqs. 2.1-2.2);
//                '-' when no blob of the hue is in view.
//   GRASP-<hue>  a top grasp on the object's part of that hue: reach above it with the palm
//                turned to straddle it (across a long part, as near the object's centre of mass
//                as the fingers fit; along a short one), descend, close the fingers with their
//                force limit; '1' when both fingers carry a load on that part.
//   PULL         draw the grasped feature 15 cm toward the robot along the table, then let go.
//   LIFT         raise the grasped feature 15 cm; '1' only if the object left the table. A head
//                grasp slips: the fingers' friction on varnished wood cannot carry the mallet.
//   REACHGRASP-<hue>  the hierarchical program of Sec. 2.3.3.2 (Fig. 2.2): a visual SEARCHTRACK
//                schema on the head (find the hue's blob, centre it), then a force SEARCHTRACK
//                schema at the fingertips around the point the head looks at (sample where along
//                the feature and how turned, close until both fingers carry a load). Its state
//                reads like a controller's, so planners use it as one skill; its schemas learn as
//                it runs (Q-learning on the reward of TRACK's 0 -> 1, M from each convergence).
// A reference outside the arm's workspace, or no grasp to pull or lift, ends in '-'.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/skills/searchtrack.hpp"
#include "core/util/rng.hpp"
#include "sim/arm_motion.hpp"
#include "sim/perception.hpp"
#include "sim/renderer.hpp"
#include "sim/skill.hpp"

namespace aspectlab::sim {

// What the robot holds and where its head looks, across skills of one trial.
struct DexterState {
  std::optional<std::string> holding;  // the hue of the grasped feature
  double pan = 0, tilt = 0;
};

const std::vector<std::string>& dexter_manual_skills();  // GRASP-red, GRASP-wood, PULL, LIFT
SkillResult run_dexter_skill(const std::string& name, Rig& rig, DexterState& state);

// REACHGRASP's two schemas, kept by the world across trials so what they learn persists.
struct ReachGraspSchemas {
  explicit ReachGraspSchemas(const CameraSpec& camera);
  skills::SearchTrackSchema visual, force;
  static skills::SearchTrackOptions visual_options();
  static skills::SearchTrackOptions force_options();
};
SkillResult run_reach_grasp(const std::string& hue, Rig& rig, DexterState& state, PinholeCamera& camera,
                            const std::function<Percept()>& look, ReachGraspSchemas& schemas, Rng& rng);

// TRACK-<hue> with the head: `look` renders and perceives with the camera where it points now.
SkillResult run_track_hue(const std::string& hue, PinholeCamera& camera, DexterState& state,
                          const std::function<Percept()>& look, const std::function<void()>& on_frame);

}  // namespace aspectlab::sim
