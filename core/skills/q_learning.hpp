// Tabular Q-learning with ε-greedy exploration (Watkins; Sec. 2.3.3, Eq. 2.5 learned from samples):
// Q(s,a) += α (r + γ max_a' Q(s',a') - Q(s,a)), the target without the max at absorbing states.
#pragma once
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/rng.hpp"

namespace aspectlab::skills {

class QLearner {
 public:
  QLearner(std::size_t states, std::size_t actions, double alpha = 0.2, double gamma = 0.9, double epsilon = 0.1);

  std::size_t choose(std::size_t state, Rng& rng) const;  // ε-greedy, greedy ties broken at random
  std::size_t greedy(std::size_t state) const;            // ties go to the lowest action index
  void update(std::size_t state, std::size_t action, double reward, std::size_t next, bool absorbing);
  double q(std::size_t state, std::size_t action) const { return q_[state * actions_ + action]; }
  bool visited(std::size_t state) const { return visits_[state] > 0; }
  int visits(std::size_t state) const { return visits_[state]; }  // updates made from it
  // What it learned, to keep: {"q": [Q row-major by state], "visits": [...]}; restore checks sizes.
  nlohmann::json state_json() const;
  void restore(const nlohmann::json& state);

 private:
  std::size_t states_, actions_;
  double alpha_, gamma_, epsilon_;
  std::vector<double> q_;
  std::vector<int> visits_;
};

}  // namespace aspectlab::skills
