// A World that samples from an object model (Fig. 3.2 used generatively): the initial
// aspect from P(x | o), each action's successor from P(x' | x, a, o) and each reading from
// p(γ_j | x') (Eq. 3.3). The whole loop runs without physics; every draw is seeded.
#pragma once
#include "core/model/object_model.hpp"
#include "core/util/rng.hpp"
#include "core/world/world.hpp"

namespace aspectlab {

class ModelWorld final : public World {
 public:
  explicit ModelWorld(const ObjectModel& model) : model_(model) {}

  void reset(const Presentation& p, std::uint64_t seed) override;
  Observation observe() override { return sample(model_.initial_programs()); }
  Observation execute(std::size_t action) override;
  std::size_t true_object() const override { return object_; }
  std::string true_aspect() const override { return model_.aspects[aspect_].name; }
  // A program is truly '+' in an aspect where it reads '+' more often than not.
  std::optional<Gamma> true_state(std::size_t program) const override {
    return model_.aspects[aspect_].p_plus[program] >= 0.5 ? Gamma::Plus : Gamma::Minus;
  }

 private:
  Observation sample(const std::vector<std::size_t>& programs);

  const ObjectModel& model_;
  Rng rng_;
  std::size_t object_ = 0;
  std::size_t aspect_ = 0;
};

}  // namespace aspectlab
