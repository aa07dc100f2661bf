// The SEARCHTRACK schema ST = (π, M) (Sec. 2.3.3.1, Definition 3): a policy π over the state
// [p_search p_track] (each in {X, -, 0, 1}) choosing among SEARCH, TRACK, SEARCH ◁ TRACK and
// TRACK ◁ SEARCH, learned by Q-learning with the reward on TRACK's 0 -> 1 transition; and a search
// distribution M = Pr(u | p(TRACK) = 1) that SEARCH samples its reference from (a new sample
// whenever SEARCH runs from p_search ∈ {X, -, 1}: not yet run, its reference out of reach, or
// reached) and that learns where TRACK converged. After N
// samples without a trackable signal the schema enters its absorbing state '-' (Definition 4).
#pragma once
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/control/controller_state.hpp"
#include "core/skills/q_learning.hpp"
#include "core/skills/search_distribution.hpp"

namespace aspectlab::skills {

enum class StAction { Search, Track, SearchSubjectToTrack, TrackSubjectToSearch };
constexpr std::size_t kStActions = 4;
std::string to_string(StAction a);  // "S", "T", "S◁T", "T◁S"

struct StState {
  control::ControllerState search = control::ControllerState::Unknown;
  control::ControllerState track = control::ControllerState::Unknown;
  std::size_t index() const;  // 0..15
  std::string name() const;   // "[X X]", as Fig. 2.1 writes it
};

// Where the schema runs: the effector (e.g. a pan/tilt head) and the signal (a motion cue).
class SearchTrackEnvironment {
 public:
  virtual ~SearchTrackEnvironment() = default;
  virtual void present(std::uint64_t seed) = 0;        // a new cue appears
  virtual std::array<double, 2> effector() const = 0;  // u now
  // One decision period of the action; SEARCH's reference is `search_reference`.
  virtual StState step(StAction a, const std::array<double, 2>& search_reference) = 0;
};

struct SearchTrackOptions {
  int max_samples = 8;  // N: SEARCH references drawn without tracking before the absorbing state
  int max_steps = 80;   // decision periods per trial
  double alpha = 0.3, gamma = 0.9, epsilon = 0.2;
};

struct SearchTrackTrial {
  int steps = 0;
  int samples = 0;
  bool tracked = false;
  control::ControllerState end = control::ControllerState::Unknown;  // '1' tracked, '-' absorbed, '0' out of time
};

// Fig. 2.1's policy as the dissertation describes it: from [X X] concurrently SEARCH and TRACK
// (S◁T); where the cue is tracked (p_track 1) keep TRACK-ing (T, or T◁S, which tracks with SEARCH
// in its nullspace); where no target is there (p_track -) SEARCH anew (S). Judged on the
// visited states of a policy_table; `why` says which state differs.
bool matches_fig_2_1(const nlohmann::json& policy_table, std::string* why = nullptr);

class SearchTrackSchema {
 public:
  SearchTrackSchema(SearchDistribution search, SearchTrackOptions options = {});
  SearchTrackTrial run_trial(SearchTrackEnvironment& env, Rng& rng, bool learn = true);
  StAction greedy(const StState& s) const { return StAction(q_.greedy(s.index())); }
  nlohmann::json policy_json() const;  // the greedy action of every state the schema has visited
  // Every state, visited or not: {"state", "visits", "greedy" (null if never visited), "q": {action: Q}}.
  nlohmann::json policy_table() const;
  // Fig. 2.1a as a graph: the visited states with their greedy action, and where that action was
  // seen to lead from each (of the decision periods this schema ran): {"nodes": [{"state",
  // "visits", "greedy"}], "edges": [{"from", "action", "to", "count", "p"}]}.
  nlohmann::json policy_graph() const;
  // What it learned, to keep and restore: {"q": QLearner state, "distribution": M}.
  nlohmann::json state_json() const { return {{"q", q_.state_json()}, {"distribution", m_.to_json()}}; }
  void restore(const nlohmann::json& state) {
    q_.restore(state.at("q"));
    m_.restore(state.at("distribution"));
  }
  const SearchDistribution& distribution() const { return m_; }
  SearchDistribution& distribution() { return m_; }

 private:
  SearchDistribution m_;
  SearchTrackOptions options_;
  QLearner q_;
  std::array<std::array<std::array<int, 16>, kStActions>, 16> seen_{};  // [s][a][s']: decision periods seen
};

}  // namespace aspectlab::skills
