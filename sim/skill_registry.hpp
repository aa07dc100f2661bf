// The skills a scene's programs run by (docs/architecture.md, "Adding a skill"). Each kind is
// registered once: its name, the kind of program it gives (visual or manual), the arguments a
// scene binds it with and how it runs. A scene binds each of its programs to a kind:
//   {"name": "GRASP-red", "kind": "manual", "skill": "top-grasp", "feature": "red"}
// so the robot's repertoire is data, and nothing in C++ dispatches on a robot's or a program's name.
#pragma once
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/rng.hpp"
#include "sim/arm_motion.hpp"
#include "sim/perception.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"
#include "sim/skill.hpp"

namespace aspectlab::sim {

class SkillMemory;

// What the robot holds and where its head looks, carried from skill to skill within a trial.
struct RobotState {
  std::optional<std::string> holding;  // the hue of the grasped feature
  double pan = 0, tilt = 0;
};

// Everything a skill acts with.
struct SkillContext {
  Rig& rig;
  RobotState& robot;
  PinholeCamera& camera;
  std::function<Percept()> look;   // render and perceive where the camera points now
  std::function<void()> on_frame;  // after the head moved, for the frames a person watches
  Rng& rng;                        // the trial's program stream
  SkillMemory& memory;             // what skills learned over earlier trials
};

// The world's truth behind a visual program, for scoring: the camera and the object's pose.
struct SkillTruth {
  const Scene& scene;
  const PinholeCamera& camera;
  const ObjectSpec& object;
  Eigen::Isometry3d pose;
};

// ProgramSpec's feature, tag, axis, region, and blob shape (eccentricity and min_area_px, each optional).
enum class SkillArgument { Feature, Tag, Axis, Region, BlobShape };

struct SkillKind {
  std::string name;
  std::string description;
  ProgramKind kind = ProgramKind::Manual;
  std::vector<SkillArgument> arguments;
  // Runs the program. A visual kind without it is a fixed camera's: running the program only
  // looks, and it ends in the state its reading shows.
  std::function<SkillResult(const ProgramSpec&, SkillContext&)> run;
  // Visual kinds: the program's reading in a percept (with the rig, for a reference's reach),
  // and its true state.
  std::function<Gamma(const ProgramSpec&, const Percept&, const Rig&)> read;
  std::function<Gamma(const ProgramSpec&, const SkillTruth&)> truth;
};

// Runs a skill and stamps its duration in simulated time.
SkillResult timed(Rig& rig, const std::function<SkillResult()>& run);

const std::vector<SkillKind>& skill_kinds();  // every registered kind, by name
const SkillKind* find_skill_kind(std::string_view name);
std::string skill_kind_names();  // "draw-grasped, lift-grasped, ..." for messages

}  // namespace aspectlab::sim
