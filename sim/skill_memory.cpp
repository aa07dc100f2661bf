#include "sim/skill_memory.hpp"

#include <stdexcept>

namespace aspectlab::sim {

ReachGraspSchemas& SkillMemory::reach_grasp(const std::string& feature, const CameraSpec& camera) {
  return reach_grasp_.try_emplace(feature, camera).first->second;
}

nlohmann::json SkillMemory::to_json() const {
  nlohmann::json schemas = nlohmann::json::object();
  for (const auto& [feature, s] : reach_grasp_)
    schemas[feature] = {{"visual", s.visual.state_json()}, {"force", s.force.state_json()}};
  return {{"format", "aspectlab.skill-memory/1"}, {"name", name_}, {"reach_grasp", schemas}};
}

SkillMemory SkillMemory::from_json(const nlohmann::json& j, const CameraSpec& camera) {
  if (!j.is_object() || j.value("format", "") != "aspectlab.skill-memory/1")
    throw std::invalid_argument("format: expected \"aspectlab.skill-memory/1\"");
  SkillMemory m(j.at("name").get<std::string>());
  for (const auto& [feature, s] : j.at("reach_grasp").items()) {
    ReachGraspSchemas& r = m.reach_grasp(feature, camera);
    for (const char* schema : {"visual", "force"}) try {
        (std::string(schema) == "visual" ? r.visual : r.force).restore(s.at(schema));
      } catch (const std::exception& e) {
        throw std::invalid_argument("reach_grasp." + feature + "." + schema + ": " + e.what());
      }
  }
  return m;
}

}  // namespace aspectlab::sim
