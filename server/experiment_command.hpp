// `aspectlab experiment NAME ...`: the command line of a registered experiment, made from its
// declaration (app/experiment_registry.hpp): one --option per parameter, plus --db (store
// the experiment and its trials), --data and --json. Values are read as the declaration says
// and checked by the same code as a REST request, so both refuse the same input alike.
#pragma once
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/experiment_registry.hpp"

namespace aspectlab::server {

class ExperimentCommand {
 public:
  ExperimentCommand(CLI::App& parent, const app::ExperimentSpec& spec);
  bool parsed() const { return cmd_->parsed(); }
  // Runs the experiment: progress lines on stderr, the findings on stdout; the exit status.
  int run() const;
  // The parameters as given on the command line (typed; unset ones absent). Throws ParameterError.
  nlohmann::json given() const;

 private:
  const app::ExperimentSpec& spec_;
  CLI::App* cmd_;
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
  std::map<std::string, CLI::Option*> options_;
  std::optional<std::string> db_;
  std::string data_;
  bool json_ = false;
};

}  // namespace aspectlab::server
