#include "server/experiment_command.hpp"

#include <cstdio>
#include <iostream>

#include "app/catalog.hpp"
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
  cmd_->add_option("--db", db_, "store the experiment and its trials (and solved policies) in this SQLite file");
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
  const json result = spec_.run(params, ctx);
  if (json_ || !spec_.print)
    std::cout << (json_ ? result.dump() : result.dump(2)) << '\n';
  else
    std::cout << spec_.print(result);
  std::cout.flush();
  return 0;
}

}  // namespace aspectlab::server
