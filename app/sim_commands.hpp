// `aspectlab sim run`: skills run one after another in the simulated world, reporting after
// each the object's pose, the tags perception found and every program's state γ; frames can be
// written as PNG files with the detections drawn on them. With --skills NAME --db FILE, what the
// skills learned (sim/skill_memory.hpp) is read from the store before and saved as a new version after.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aspectlab::app {

struct SimRunOptions {
  std::string scene = "two-boxes";
  std::optional<std::string> model;   // program and object names; default: the model named like the scene
  std::optional<std::string> object;  // drawn from the seed when absent
  std::uint64_t seed = 1;
  std::vector<std::string> actions;
  std::optional<std::string> out;  // directory for frame PNGs
  std::string data_dir;
  std::optional<std::string> skills;  // a stored SkillMemory's name (needs db)
  std::optional<std::string> db;
  bool json = false;
};

int run_sim(const SimRunOptions& o);

}  // namespace aspectlab::app
