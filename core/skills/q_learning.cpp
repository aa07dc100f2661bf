#include "core/skills/q_learning.hpp"

#include <algorithm>
#include <stdexcept>

namespace aspectlab::skills {

QLearner::QLearner(std::size_t states, std::size_t actions, double alpha, double gamma, double epsilon)
    : states_(states),
      actions_(actions),
      alpha_(alpha),
      gamma_(gamma),
      epsilon_(epsilon),
      q_(states * actions, 0.0),
      visits_(states, 0) {
  if (!states || !actions) throw std::invalid_argument("Q-learning needs states and actions");
}

std::size_t QLearner::greedy(std::size_t s) const {
  std::size_t best = 0;
  for (std::size_t a = 1; a < actions_; ++a)
    if (q(s, a) > q(s, best)) best = a;
  return best;
}

std::size_t QLearner::choose(std::size_t s, Rng& rng) const {
  if (std::uniform_real_distribution<double>(0, 1)(rng) < epsilon_)
    return std::uniform_int_distribution<std::size_t>(0, actions_ - 1)(rng);
  // Greedy, with ties broken at random: an untried state explores all its actions alike.
  const double best = q(s, greedy(s));
  std::vector<std::size_t> ties;
  for (std::size_t a = 0; a < actions_; ++a)
    if (q(s, a) >= best - 1e-12) ties.push_back(a);
  return ties[std::uniform_int_distribution<std::size_t>(0, ties.size() - 1)(rng)];
}

void QLearner::update(std::size_t s, std::size_t a, double r, std::size_t next, bool absorbing) {
  const double target = r + (absorbing ? 0.0 : gamma_ * q(next, greedy(next)));
  q_[s * actions_ + a] += alpha_ * (target - q(s, a));
  ++visits_[s];
}

nlohmann::json QLearner::state_json() const { return {{"q", q_}, {"visits", visits_}}; }

void QLearner::restore(const nlohmann::json& state) {
  auto q = state.at("q").get<std::vector<double>>();
  auto visits = state.at("visits").get<std::vector<int>>();
  if (q.size() != q_.size() || visits.size() != visits_.size())
    throw std::invalid_argument("a Q table of " + std::to_string(q.size()) + " values for " +
                                std::to_string(visits.size()) + " states does not fit " + std::to_string(states_) +
                                " states x " + std::to_string(actions_) + " actions");
  q_ = std::move(q);
  visits_ = std::move(visits);
}

}  // namespace aspectlab::skills
