#include "sim/skill_registry.hpp"

#include <algorithm>

#include "sim/camera_skills.hpp"
#include "sim/dexter_skills.hpp"
#include "sim/ubot_skills.hpp"

namespace aspectlab::sim {

SkillResult timed(Rig& rig, const std::function<SkillResult()>& run) {
  const double start = rig.world.time();
  SkillResult r = run();
  r.duration_s = rig.world.time() - start;
  return r;
}

const std::vector<SkillKind>& skill_kinds() {
  static const std::vector<SkillKind> kinds = [] {
    std::vector<SkillKind> all;
    for (auto group : {camera_skill_kinds(), dexter_skill_kinds(), ubot_skill_kinds()})
      for (SkillKind& k : group) all.push_back(std::move(k));
    std::sort(all.begin(), all.end(), [](const SkillKind& a, const SkillKind& b) { return a.name < b.name; });
    return all;
  }();
  return kinds;
}

const SkillKind* find_skill_kind(std::string_view name) {
  for (const SkillKind& k : skill_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

std::string skill_kind_names() {
  std::string out;
  for (const SkillKind& k : skill_kinds()) out += (out.empty() ? "" : ", ") + k.name;
  return out;
}

}  // namespace aspectlab::sim
