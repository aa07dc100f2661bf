// A learned or hand-written object model (Sec. 3.1.2, Fig. 3.2): objects O as distributions
// over mutually exclusive aspects X, P(x | o), with action-conditioned aspect transitions
// P(x' | x, a, o) — the two time slices of the DBN. Every program is also an action.
// The model is immutable once built; trial state (belief, world) lives elsewhere.
#pragma once
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/aspect.hpp"
#include "core/model/program.hpp"

namespace aspectlab {

struct Successor {
  std::size_t aspect = 0;
  double p = 0.0;
  bool operator==(const Successor&) const = default;
};

// One row P(· | x, a, o) of a sparse transition matrix.
using TransitionRow = std::vector<Successor>;

struct ObjectClass {
  std::string name;
  std::vector<double> prior;                           // P(x | o), indexed by aspect
  std::vector<std::vector<TransitionRow>> transition;  // [action][aspect] -> P(x' | x, a, o)
  // P(x | o, presented in r): a learned model's prior for each region the object was presented
  // in (the scene's placement regions); empty when the model has one prior for every presentation.
  std::map<std::string, std::vector<double>> prior_when_presented;
};

class ObjectModel {
 public:
  std::string name;
  std::string description;
  // Where the model came from, kept with it: for a learned model the scene, seed, episodes,
  // learner settings and version that reproduce it; null when the file says nothing.
  nlohmann::json provenance;
  std::vector<Program> programs;
  std::vector<Aspect> aspects;
  std::vector<ObjectClass> objects;
  // The presentation region the priors are for ("" = every presentation): see presented_in.
  std::string presented;

  std::size_t num_programs() const { return programs.size(); }
  std::size_t num_actions() const { return programs.size(); }
  std::size_t num_aspects() const { return aspects.size(); }
  std::size_t num_objects() const { return objects.size(); }

  std::optional<std::size_t> find_program(std::string_view n) const { return find(programs, n); }
  std::optional<std::size_t> find_aspect(std::string_view n) const { return find(aspects, n); }
  std::optional<std::size_t> find_object(std::string_view n) const { return find(objects, n); }

  // The programs whose state is read after executing action a: every visual program
  // (the camera runs them concurrently) and a itself.
  std::vector<std::size_t> observed_programs(std::size_t action) const {
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < programs.size(); ++j)
      if (programs[j].kind == ProgramKind::Visual || j == action) out.push_back(j);
    return out;
  }

  // The programs read at the start of a trial, before any action.
  std::vector<std::size_t> initial_programs() const {
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < programs.size(); ++j)
      if (programs[j].kind == ProgramKind::Visual) out.push_back(j);
    return out;
  }

  const TransitionRow& successors(std::size_t object, std::size_t action, std::size_t aspect) const {
    return objects[object].transition[action][aspect];
  }

 private:
  template <class T>
  static std::optional<std::size_t> find(const std::vector<T>& v, std::string_view n) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].name == n) return i;
    return std::nullopt;
  }
};

// The model for an object presented in `region`: each object's prior becomes its prior for that
// region (an object never presented there keeps its one prior), and `presented` names it (so a
// policy solved from it is not mistaken for another's). Throws std::invalid_argument when no
// object was presented there.
inline ObjectModel presented_in(ObjectModel m, const std::string& region) {
  bool known = false;
  for (ObjectClass& o : m.objects)
    if (const auto it = o.prior_when_presented.find(region); it != o.prior_when_presented.end()) {
      o.prior = it->second;
      known = true;
    }
  if (!known)
    throw std::invalid_argument("model '" + m.name + "' has no prior for objects presented in region '" + region + "'");
  m.presented = region;
  return m;
}

}  // namespace aspectlab
