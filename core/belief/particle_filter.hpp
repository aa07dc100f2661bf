// The particle filter over (object, aspect) hypotheses (Sec. 4.1): sequential importance
// resampling. Prediction draws each particle's successor from P(x' | x, a, o) (Eq. 4.1 by
// sampling); correction weights it by p(z | x') (Eq. 3.3); when the effective sample size
// 1 / Σ w² falls below a fraction of the particle count, systematic resampling restores equal
// weights. The belief it reports is the weighted histogram of its particles.
#pragma once
#include <cstdint>
#include <vector>

#include "core/belief/belief_filter.hpp"
#include "core/util/rng.hpp"

namespace aspectlab {

struct ParticleFilterOptions {
  std::size_t particles = 2000;
  double resample_below = 0.5;  // resample when ESS < this × particles
};

class ParticleFilter final : public BeliefFilter {
 public:
  ParticleFilter(const ObjectModel& model, ParticleFilterOptions options = {});
  std::string name() const override { return "particles"; }
  void seed(std::uint64_t s) override { rng_.seed(s); }
  void reset() override;
  void predict(std::size_t action) override;
  bool correct(const Observation& z) override;
  const Belief& belief() const override { return belief_; }

  double effective_sample_size() const;
  // The smallest effective sample size a correction left since reset (before any resampling):
  // the belief's sampling error scales with 1 / sqrt of it, not of the particle count.
  double min_effective_sample_size() const { return min_ess_; }
  int resamplings() const { return resamplings_; }

 private:
  struct Particle {
    std::size_t object, aspect;
  };
  void resample();
  void update_belief();
  std::size_t draw(const std::vector<double>& p);

  const ObjectModel& model_;
  ParticleFilterOptions options_;
  Rng rng_;
  std::vector<Particle> particles_;
  std::vector<double> weights_;
  Belief belief_;
  int resamplings_ = 0;
  double min_ess_ = 0;
};

}  // namespace aspectlab
