// The Dexter scenario's skills (Sec. 3.2): a pan/tilt camera head and an arm with a parallel
// gripper, acting on objects with hue features (the mallet's red handle and wooden head). Each is
// a registered skill kind (sim/skill_registry.hpp); the scene binds programs to them, as the
// mallet scene binds TRACK-red to track-hue with feature red:
//   track-hue    servo the head so the hue's largest blob sits at the image centre: an image
//                centroid potential over (pan, tilt) with J from the intrinsics (Eqs. 2.1-2.2);
//                '-' when no blob of the hue is in view.
//   top-grasp    a top grasp on the object's part of that hue: reach above it with the palm
//                turned to straddle it (across a long part, as near the object's centre of mass
//                as the fingers fit; along a short one), descend, close the fingers with their
//                force limit; '1' when both fingers carry a load on that part.
//   draw-grasped draw the grasped feature 15 cm toward the robot along the table, then let go.
//   lift-grasped raise the grasped feature 15 cm; '1' only if the object left the table. A head
//                grasp slips: the fingers' friction on varnished wood cannot carry the mallet.
//   place-grasped carry the grasped object, raised, over a placement region of the scene (the
//                skill's "region"), lower it and let go; '1' when it rests inside the region,
//                '-' when the load left the fingers on the way (a head grasp slips, as on LIFT).
//   reach-grasp  the hierarchical program of Sec. 2.3.3.2 (Fig. 2.2): a visual SEARCHTRACK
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
#include "sim/skill_registry.hpp"

namespace aspectlab::sim {

// top-grasp, draw-grasped, lift-grasped, reach-grasp and track-hue.
std::vector<SkillKind> dexter_skill_kinds();

// REACHGRASP's two schemas, kept across trials in a SkillMemory so what they learn persists.
struct ReachGraspSchemas {
  explicit ReachGraspSchemas(const CameraSpec& camera);
  skills::SearchTrackSchema visual, force;
  static skills::SearchTrackOptions visual_options();
  static skills::SearchTrackOptions force_options();
};

}  // namespace aspectlab::sim
