// The particle filter over (object, aspect) hypotheses (Sec. 4.1): sequential importance
// resampling. Prediction draws each particle's successor from P(x' | x, a, o) (Eq. 4.1 by
// sampling); correction weights it by p(z | x') (Eq. 3.3); when the effective sample size
// 1 / Σ w² falls below a fraction of the particle count, systematic resampling restores equal
// weights. The belief it reports is the weighted histogram of its particles.
// Where the world has continuous state — observations that measure the object's position on the
// table — each particle also carries a position: drawn around the first measurement, diffused by
// manual actions (which may move the object; visual ones do not), weighted by a Gaussian
// measurement model, and drawn anew around a measurement that would leave under 2% of them
// carrying the position (sensor resetting: a pull can move a box further than any diffusion a
// filter should carry). The object models say nothing of pose, so it does not inform recognition;
// the filter reports it as pose().
#pragma once
#include <cstdint>
#include <vector>

#include "core/belief/belief_filter.hpp"
#include "core/util/rng.hpp"

namespace aspectlab {

struct ParticleFilterOptions {
  std::size_t particles = 2000;
  double resample_below = 0.5;       // resample when ESS < this × particles
  double position_sigma = 0.03;      // m: the measurement's standard deviation
  double manual_motion_sigma = 0.1;  // m: how far a manual action may move it, per axis (PULL: 10-20 cm)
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
  std::optional<PoseEstimate> pose() const override;

  double effective_sample_size() const;
  // The smallest effective sample size a correction left since reset (before any resampling):
  // the belief's sampling error scales with 1 / sqrt of it, not of the particle count.
  double min_effective_sample_size() const { return min_ess_; }
  int resamplings() const { return resamplings_; }

 private:
  struct Particle {
    std::size_t object, aspect;
    std::array<double, 2> xy{0, 0};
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
  bool tracking_pose_ = false;  // a position has been measured since reset
};

}  // namespace aspectlab
