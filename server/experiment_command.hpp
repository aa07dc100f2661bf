// `aspectlab experiment NAME ...`: the command line of a registered experiment, made from its
// declaration (app/experiment_registry.hpp): one --option per parameter, plus --db (store
// the experiment and its trials), --data and --json, and for a batch that runs in shards
// --shard I/N and --experiment-key (app/experiment_shards.hpp). Values are read as the declaration says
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
  int run_shard(const nlohmann::json& params, db::Store& store, app::ExperimentContext& ctx) const;
  void print(const nlohmann::json& result) const;
  void finish_merged(db::Store& store, std::int64_t id, const std::vector<nlohmann::json>& shards) const;

  std::optional<std::string> db_, shard_, key_;
  std::string data_;
  bool json_ = false;
};

// `aspectlab experiment results ID --db DB`: a stored experiment's findings; for a sharded one,
// its shards (done, running, failed, missing) and the findings of those done, merged.
class ExperimentResultsCommand {
 public:
  explicit ExperimentResultsCommand(CLI::App& parent);
  bool parsed() const { return cmd_->parsed(); }
  int run() const;

 private:
  CLI::App* cmd_;
  std::int64_t id_ = 0;
  std::string db_;
  bool json_ = false;
};

}  // namespace aspectlab::server
