// What the robot's skills learn and keep from trial to trial (docs/architecture.md, "Simulation"):
// REACHGRASP's visual and force SEARCHTRACK schemas (Sec. 2.3.3.2), one pair per feature. It is a
// named object that its owner passes to every world that should share it and saves or restores
// as JSON, so what the skills learned is neither hidden inside one world nor lost with it.
#pragma once
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/dexter_skills.hpp"

namespace aspectlab::sim {

class SkillMemory {
 public:
  explicit SkillMemory(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }

  // The schemas of REACHGRASP on a feature, new (nothing learned) the first time.
  ReachGraspSchemas& reach_grasp(const std::string& feature, const CameraSpec& camera);
  std::size_t size() const { return reach_grasp_.size(); }

  // {"format": "aspectlab.skill-memory/1", "name", "reach_grasp": {feature: {"visual", "force"}}}
  nlohmann::json to_json() const;
  // What to_json() wrote, for a head with `camera`'s limits; throws std::invalid_argument naming the field.
  static SkillMemory from_json(const nlohmann::json& j, const CameraSpec& camera);

 private:
  std::string name_;
  std::map<std::string, ReachGraspSchemas> reach_grasp_;
};

}  // namespace aspectlab::sim
