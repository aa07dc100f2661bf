#include "core/skills/searchtrack.hpp"

namespace aspectlab::skills {

using control::ControllerState;

std::string to_string(StAction a) {
  switch (a) {
    case StAction::Search:
      return "S";
    case StAction::Track:
      return "T";
    case StAction::SearchSubjectToTrack:
      return "S◁T";
    case StAction::TrackSubjectToSearch:
      return "T◁S";
  }
  return "?";
}

namespace {

std::size_t code(ControllerState p) {
  switch (p) {
    case ControllerState::Unknown:
      return 0;
    case ControllerState::NoReference:
      return 1;
    case ControllerState::Transient:
      return 2;
    case ControllerState::Converged:
      return 3;
  }
  return 0;
}

bool runs_search(StAction a) { return a != StAction::Track; }

}  // namespace

std::size_t StState::index() const { return 4 * code(search) + code(track); }
std::string StState::name() const {
  return std::string("[") + control::to_char(search) + " " + control::to_char(track) + "]";
}

SearchTrackSchema::SearchTrackSchema(SearchDistribution search, SearchTrackOptions options)
    : m_(std::move(search)), options_(options), q_(16, kStActions, options.alpha, options.gamma, options.epsilon) {}

SearchTrackTrial SearchTrackSchema::run_trial(SearchTrackEnvironment& env, Rng& rng, bool learn) {
  env.present(rng());
  SearchTrackTrial out;
  StState s;
  std::array<double, 2> reference = env.effector();
  bool have_reference = false;
  for (; out.steps < options_.max_steps; ++out.steps) {
    const StAction a = learn ? StAction(q_.choose(s.index(), rng)) : greedy(s);
    if (runs_search(a) &&
        (!have_reference || s.search == ControllerState::Unknown || s.search == ControllerState::Converged ||
         s.search == ControllerState::NoReference)) {  // a reference found unreachable is drawn anew
      if (out.samples == options_.max_samples) {       // nothing found after N samples: absorbing
        if (learn) q_.update(s.index(), std::size_t(a), 0.0, s.index(), true);
        out.end = ControllerState::NoReference;
        return out;
      }
      reference = m_.sample(rng);
      have_reference = true;
      ++out.samples;
    }
    const StState next = env.step(a, reference);
    ++seen_[s.index()][std::size_t(a)][next.index()];
    const bool rewarded = s.track == ControllerState::Transient && next.track == ControllerState::Converged;
    if (learn) q_.update(s.index(), std::size_t(a), rewarded ? 1.0 : 0.0, next.index(), rewarded);
    s = next;
    if (rewarded) {
      if (learn) m_.add(env.effector());  // where TRACK converged: M learns it
      out.tracked = true;
      out.end = ControllerState::Converged;
      ++out.steps;
      return out;
    }
  }
  out.end = ControllerState::Transient;
  return out;
}

nlohmann::json SearchTrackSchema::policy_json() const {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& row : policy_table())
    if (!row["greedy"].is_null()) p[row["state"].get<std::string>()] = row["greedy"];
  return p;
}

nlohmann::json SearchTrackSchema::policy_table() const {
  nlohmann::json rows = nlohmann::json::array();
  const ControllerState all[] = {ControllerState::Unknown, ControllerState::NoReference, ControllerState::Transient,
                                 ControllerState::Converged};
  for (const auto a : all)
    for (const auto b : all) {
      const StState s{a, b};
      const int n = q_.visits(s.index());
      nlohmann::json q = nlohmann::json::object();
      if (n > 0)
        for (std::size_t k = 0; k < kStActions; ++k) q[to_string(StAction(k))] = q_.q(s.index(), k);
      rows.push_back({{"state", s.name()},
                      {"visits", n},
                      {"greedy", n > 0 ? nlohmann::json(to_string(greedy(s))) : nlohmann::json(nullptr)},
                      {"q", q}});
    }
  return rows;
}

nlohmann::json SearchTrackSchema::policy_graph() const {
  nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
  const ControllerState all[] = {ControllerState::Unknown, ControllerState::NoReference, ControllerState::Transient,
                                 ControllerState::Converged};
  std::vector<StState> states;
  for (const auto a : all)
    for (const auto b : all) states.push_back({a, b});
  for (const StState& s : states) {
    if (q_.visits(s.index()) == 0) continue;
    const StAction a = greedy(s);
    nodes.push_back({{"state", s.name()}, {"visits", q_.visits(s.index())}, {"greedy", to_string(a)}});
    const auto& row = seen_[s.index()][std::size_t(a)];
    int total = 0;
    for (const int n : row) total += n;
    for (const StState& t : states)
      if (const int n = row[t.index()]; n > 0)
        edges.push_back(
            {{"from", s.name()}, {"action", to_string(a)}, {"to", t.name()}, {"count", n}, {"p", double(n) / total}});
  }
  return {{"nodes", nodes}, {"edges", edges}};
}

bool matches_fig_2_1(const nlohmann::json& table, std::string* why) {
  const auto differs = [&](const std::string& state, const std::string& got, const std::string& want) {
    if (why) *why = state + " takes " + got + ", the dissertation's policy " + want;
    return false;
  };
  bool saw_start = false;
  for (const auto& row : table) {
    if (row["greedy"].is_null()) continue;
    const std::string state = row["state"], a = row["greedy"];
    const char track = state[3];  // "[S T]"
    if (state == "[X X]") {
      saw_start = true;
      if (a != "S◁T") return differs(state, a, "S◁T");
    } else if (track == '1' && a != "T" && a != "T◁S") {
      return differs(state, a, "T (or T◁S)");
    } else if (track == '-' && a != "S") {
      return differs(state, a, "S");
    }
  }
  if (!saw_start) {
    if (why) *why = "[X X] never visited";
    return false;
  }
  if (why) why->clear();
  return true;
}

}  // namespace aspectlab::skills
