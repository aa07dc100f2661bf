// Object models learned from interaction (Sec. 3.1): aspects are not declared but found as the
// distinct, reliable patterns of program states in what the robot observed — a Bernoulli
// mixture fitted by EM, with entries never observed (a manual program not run) left out of
// both steps, its number of components chosen by BIC — giving p(γ_j | x) (Eq. 3.3). Baum-Welch
// over each exploration episode then refines it (the DBN of Fig. 3.2 as an HMM with known
// object and actions): components whose manual readings are mixed are split when the emission
// BIC allows, and P(x | o) and P(x' | x, a, o) come out Dirichlet-smoothed (the pseudo-count of a
// transition row on "nothing changes"). A second start is refined the same way: one aspect per
// snapshot of the programs read at every observation (Sec. 3.1.1) seen often enough; the HMM's
// BIC, counting the transitions it uses, keeps the better. Where the records say where each
// episode's object was presented, P(x | o) is also given per region, from the episodes' smoothed
// first aspects. The result is an ordinary ObjectModel: every planner runs on it unchanged.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/model/object_model.hpp"

namespace aspectlab {

// One observation z read after an action (or at the start of an episode), with every
// program's state: 1 '+', 0 '-', -1 not observed.
struct InteractionRecord {
  std::size_t object = 0;  // the label: which object was presented
  int episode = 0;
  std::optional<std::size_t> action;  // none for the first observation of an episode
  std::vector<int> gamma;
  std::string presented;  // the region the episode's object was presented in ("" when not known)
};

struct AspectLearningOptions {
  int min_aspects = 2, max_aspects = 24;
  int restarts = 4;
  int iterations = 200;
  double dirichlet = 0.5;  // pseudo-count per cell of P(x | o) and P(x' | x, a, o)
  std::uint64_t seed = 1;
  std::function<void(const std::string&)> progress;
  std::function<void(int aspects, double bic)> on_bic;  // each K the mixture tries, as it is scored
};

struct LearnedModel {
  ObjectModel model;
  int aspects = 0;
  double bic = 0;
  std::vector<std::pair<int, double>> bic_by_k;  // every K tried
};

LearnedModel learn_object_model(std::string name, std::vector<Program> programs, std::vector<std::string> objects,
                                const std::vector<InteractionRecord>& records, const AspectLearningOptions& options);

}  // namespace aspectlab
