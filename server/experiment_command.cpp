#include "server/experiment_command.hpp"

#include <cstdio>
#include <iostream>

#include "app/catalog.hpp"
#include "app/experiment_shards.hpp"
#include "app/experiments.hpp"

namespace aspectlab::server {

using app::Parameter;
using app::ParameterError;
using nlohmann::json;

ExperimentCommand::ExperimentCommand(CLI::App& parent, const app::ExperimentSpec& spec)
    : spec_(spec), cmd_(parent.add_subcommand(spec.name, spec.description)), data_(app::default_data_dir().string()) {
  for (const Parameter& p : spec.parameters) {
    std::string help = p.description;
    if (!p.choices.empty()) {
      help += " (";
      for (std::size_t i = 0; i < p.choices.size(); ++i) help += (i ? " | " : "") + p.choices[i];
      help += ")";
    }
    if (p.type == Parameter::Type::Flag) {
      options_[p.name] = cmd_->add_flag(p.cli_name(), flags_[p.name], help);
      continue;
    }
    CLI::Option* o = cmd_->add_option(p.cli_name(), values_[p.name], help);
    if (!p.default_value.is_null())
      o->default_str(p.default_value.is_string() ? p.default_value.get<std::string>() : p.default_value.dump());
    options_[p.name] = o;
  }
  cmd_->add_option("--db", db_,
                   "store the experiment and its trials (and solved policies) here: an SQLite file or a "
                   "postgresql:// URL");
  if (spec.merge) {
    cmd_->add_option("--shard", shard_,
                     "run shard I/N only: the trials k with k mod N = I, stored under the one experiment all N "
                     "shards join (needs --db); a shard that succeeded is not run again, a failed one is rerun whole");
    cmd_->add_option("--experiment-key", key_,
                     "the key the shards of one experiment meet by (default: the name and a fingerprint of the "
                     "parameters)");
  }
  cmd_->add_option("--data", data_, "data directory (models/, scenes/)")->capture_default_str();
  cmd_->add_flag("--json", json_, "print one JSON object instead of a table");
}

json ExperimentCommand::given() const {
  json out = json::object();
  for (const Parameter& p : spec_.parameters) {
    if (options_.at(p.name)->count() == 0) continue;
    if (p.type == Parameter::Type::Flag) {
      out[p.name] = flags_.at(p.name);
      continue;
    }
    const std::string& v = values_.at(p.name);
    const auto bad = [&](const char* what) {
      throw ParameterError(p.name, "wrong_type", p.cli_name() + ": expected " + what + ", got '" + v + "'");
    };
    try {
      std::size_t used = 0;
      if (p.type == Parameter::Type::Integer) {
        const long long x = std::stoll(v, &used);
        if (used != v.size()) bad("an integer");
        out[p.name] = std::int64_t(x);
      } else if (p.type == Parameter::Type::Number) {
        const double x = std::stod(v, &used);
        if (used != v.size()) bad("a number");
        out[p.name] = x;
      } else {
        out[p.name] = v;
      }
    } catch (const std::logic_error&) {  // stoll/stod: not a number, or out of range
      if (p.type == Parameter::Type::Integer) bad("an integer");
      bad("a number");
    }
  }
  return out;
}

int ExperimentCommand::run() const {
  json params;
  try {
    params = app::ExperimentRegistry::read_parameters(spec_, given(), false);
  } catch (const ParameterError& e) {
    // The REST wording names the JSON field; here the option is what the user typed.
    std::string message = e.what();
    for (const Parameter& p : spec_.parameters)
      if (p.name == e.field && !e.detail.empty()) message = p.cli_name() + " " + e.detail;
    std::fprintf(stderr, "aspectlab: %s %s\n", spec_.name.c_str(), message.c_str());
    return 2;
  }
  const std::unique_ptr<db::Store> store = app::open_store(db_);
  app::ExperimentContext ctx;
  ctx.store = store.get();
  ctx.data_dir = data_;
  ctx.progress = [this](const json& p) {
    const std::string line = spec_.progress_line ? spec_.progress_line(p) : p.dump();
    if (!line.empty()) std::fprintf(stderr, "%s\n", line.c_str());
  };
  if (shard_) {
    if (!store) {
      std::fprintf(stderr, "aspectlab: %s --shard needs --db: the store its shards share\n", spec_.name.c_str());
      return 2;
    }
    return run_shard(params, *store, ctx);
  }
  print(spec_.run(params, ctx));
  return 0;
}

void ExperimentCommand::print(const json& result) const {
  if (json_ || !spec_.print)
    std::cout << (json_ ? result.dump() : result.dump(2)) << '\n';
  else
    std::cout << spec_.print(result);
  std::cout.flush();
}

int ExperimentCommand::run_shard(const json& params, db::Store& store, app::ExperimentContext& ctx) const {
  app::Shard shard;
  try {
    shard = app::parse_shard(*shard_);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "aspectlab: %s --shard: %s\n", spec_.name.c_str(), e.what());
    return 2;
  }
  const std::string key = key_ ? *key_ : app::default_experiment_key(spec_.name, params);
  std::int64_t id = 0;
  try {
    id = store.join_experiment(key, spec_.name, params);
    if (store.claim_shard(id, shard.index, shard.count) == db::Store::ShardClaim::AlreadyDone) {
      std::fprintf(stderr, "%s: shard %s of experiment %lld (key %s) has succeeded already; nothing to run\n",
                   spec_.name.c_str(), shard.text().c_str(), static_cast<long long>(id), key.c_str());
      // (A run that stopped between its shard's end and the merge left the experiment open.)
      if (store.experiment(id)->status != db::RunStatus::Succeeded)
        if (const auto all = store.completed_shards(id)) finish_merged(store, id, *all);
      for (const db::ShardRecord& s : store.shards(id))
        if (s.index == shard.index) print(s.summary);
      return 0;
    }
  } catch (const db::DbError& e) {
    std::fprintf(stderr, "aspectlab: %s --shard %s: %s\n", spec_.name.c_str(), shard.text().c_str(), e.what());
    return 1;
  }
  std::fprintf(stderr, "%s: shard %s of experiment %lld (key %s)\n", spec_.name.c_str(), shard.text().c_str(),
               static_cast<long long>(id), key.c_str());
  ctx.shard = shard;
  ctx.experiment_id = id;
  json result;
  try {
    result = spec_.run(params, ctx);
  } catch (const std::exception& e) {
    store.finish_shard(id, shard.index, db::RunStatus::Failed, e.what(), nullptr);
    throw;
  }
  if (const auto all = store.finish_shard(id, shard.index, db::RunStatus::Succeeded, std::nullopt, result))
    finish_merged(store, id, *all);
  print(result);
  return 0;
}

void ExperimentCommand::finish_merged(db::Store& store, std::int64_t id, const std::vector<json>& shards) const {
  json merged = spec_.merge(shards);
  merged.erase("shard");
  merged["experiment_id"] = id;
  store.finish_experiment(id, db::RunStatus::Succeeded, merged);
  std::fprintf(stderr, "%s: every shard of experiment %lld has succeeded; its findings are merged\n",
               spec_.name.c_str(), static_cast<long long>(id));
}

ExperimentResultsCommand::ExperimentResultsCommand(CLI::App& parent)
    : cmd_(parent.add_subcommand("results", "a stored experiment's findings; a sharded one's shards, merged")) {
  cmd_->add_option("id", id_, "the experiment's id")->required();
  cmd_->add_option("--db", db_, "the store: an SQLite file or a postgresql:// URL")->required();
  cmd_->add_flag("--json", json_, "print one JSON object");
}

int ExperimentResultsCommand::run() const {
  db::Store store(db_);
  const auto e = store.experiment(id_);
  if (!e) {
    std::fprintf(stderr, "aspectlab: experiment results: no experiment %lld in %s\n", static_cast<long long>(id_),
                 db::printable_location(db_).c_str());
    return 1;
  }
  const json shards = app::shard_report(store, *e);
  const json findings = shards.is_null() ? e->summary : shards["findings"];
  if (json_) {
    std::cout << json{{"experiment_id", e->id},
                      {"name", e->name},
                      {"status", db::to_string(e->status)},
                      {"key", e->key ? json(*e->key) : json(nullptr)},
                      {"trials", e->trial_count},
                      {"shards", shards},
                      {"findings", findings}}
                     .dump()
              << '\n';
    return 0;
  }
  std::printf("experiment %lld  %s  %s  %lld trial(s)\n", static_cast<long long>(e->id), e->name.c_str(),
              std::string(db::to_string(e->status)).c_str(), static_cast<long long>(e->trial_count));
  if (!shards.is_null()) {
    const auto list = [](const json& a) {
      std::string s;
      for (const json& x : a) s += (s.empty() ? "" : ", ") + (x.is_object() ? x["index"].dump() : x.dump());
      return s.empty() ? std::string("none") : s;
    };
    std::printf("shards  %zu of %d succeeded; running: %s; failed: %s; missing: %s\n", shards["succeeded"].size(),
                shards["count"].get<int>(), list(shards["running"]).c_str(), list(shards["failed"]).c_str(),
                list(shards["missing"]).c_str());
    if (!shards["complete"].get<bool>() && !findings.is_null())
      std::printf("(the findings below are of the succeeded shards only)\n");
  }
  if (findings.is_null()) {
    std::printf("no findings yet\n");
    return 0;
  }
  const app::ExperimentSpec* spec = app::ExperimentRegistry::instance().find(e->name);
  std::cout << (spec && spec->print ? spec->print(findings) : findings.dump(2) + "\n");
  return 0;
}

}  // namespace aspectlab::server
