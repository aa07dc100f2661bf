// `aspectlab learn`: the robot explores — each episode one object presented in the sim world
// (the label), random skills run, every observation recorded with each program's state — and an
// object model is learned from the records (core/model/aspect_learning), written as a model file
// and stored as a new immutable model version.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace aspectlab::server {

struct LearnOptions {
  std::string scene = "two-boxes";
  int episodes = 240;
  int steps = 6;  // skills per episode
  std::uint64_t seed = 1;
  std::optional<std::string> name;  // the learned model's name; default <scene>-learned
  std::optional<std::string> out;
  std::optional<std::string> db;
  std::string data_dir;
  bool json = false;
};

int run_learn(const LearnOptions& o);

}  // namespace aspectlab::server
