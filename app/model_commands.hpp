// `aspectlab model show|atg`: an object model read by people — its programs, aspects with their
// program-state patterns and transitions — and its Aspect Transition Graph as DOT or JSON.
#pragma once
#include <optional>
#include <string>

namespace aspectlab::app {

struct ModelShowOptions {
  std::string model;  // a file, a scenario name, or a stored model id (with --db)
  std::optional<std::string> db;
  std::string data_dir;
  // atg only:
  std::optional<std::string> object;  // default: the model's first object
  std::string format = "dot";         // dot | json
  double min_probability = 0.05;
};

int run_model_show(const ModelShowOptions& o);
int run_model_atg(const ModelShowOptions& o);

}  // namespace aspectlab::app
