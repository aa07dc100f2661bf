#include "core/belief/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace aspectlab {

ParticleFilter::ParticleFilter(const ObjectModel& model, ParticleFilterOptions options)
    : model_(model), options_(options), rng_(1) {
  if (options_.particles == 0) throw std::invalid_argument("a particle filter needs at least one particle");
  reset();
}

std::size_t ParticleFilter::draw(const std::vector<double>& p) {
  double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
  for (std::size_t i = 0; i < p.size(); ++i) {
    u -= p[i];
    if (u < 0) return i;
  }
  return p.size() - 1;
}

void ParticleFilter::reset() {
  particles_.resize(options_.particles);
  weights_.assign(options_.particles, 1.0 / double(options_.particles));
  std::uniform_int_distribution<std::size_t> object(0, model_.num_objects() - 1);
  for (Particle& q : particles_) {
    q.object = object(rng_);
    q.aspect = draw(model_.objects[q.object].prior);
  }
  resamplings_ = 0;
  min_ess_ = double(options_.particles);
  tracking_pose_ = false;
  update_belief();
}

void ParticleFilter::predict(std::size_t action) {
  for (Particle& q : particles_) {
    const TransitionRow& row = model_.successors(q.object, action, q.aspect);
    double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
    for (const Successor& s : row) {
      u -= s.p;
      if (u < 0) {
        q.aspect = s.aspect;
        break;
      }
    }
    if (u >= 0 && !row.empty()) q.aspect = row.back().aspect;  // rounding
  }
  if (tracking_pose_ && model_.programs.at(action).kind == ProgramKind::Manual) {
    std::normal_distribution<double> move(0.0, options_.manual_motion_sigma);
    for (Particle& q : particles_) q.xy = {q.xy[0] + move(rng_), q.xy[1] + move(rng_)};
  }
  update_belief();
}

bool ParticleFilter::correct(const Observation& z) {
  // The measurement's likelihood for each particle's position, when there is one.
  std::vector<double> pose_likelihood;
  if (z.object_xy) {
    const double sigma = options_.position_sigma;
    double sum = 0, sum_sq = 0;
    for (const Particle& q : particles_) {
      const double d = std::hypot(q.xy[0] - (*z.object_xy)[0], q.xy[1] - (*z.object_xy)[1]);
      pose_likelihood.push_back(std::exp(-0.5 * (d / sigma) * (d / sigma)));
      sum += pose_likelihood.back();
      sum_sq += pose_likelihood.back() * pose_likelihood.back();
    }
    // The first measurement, or one that would leave fewer than 2% of the particles carrying the
    // position (an action moved the object further than the motion model allows): positions
    // start anew around it (sensor resetting) instead of leaning on the few nearest particles.
    const bool lost = !(sum * sum > 0.02 * double(particles_.size()) * sum_sq);
    if (!tracking_pose_ || lost) {
      std::normal_distribution<double> noise(0.0, sigma);
      for (Particle& q : particles_) q.xy = {(*z.object_xy)[0] + noise(rng_), (*z.object_xy)[1] + noise(rng_)};
      pose_likelihood.clear();
      tracking_pose_ = true;
    }
  }
  std::vector<double> w(weights_.size());
  double total = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    w[i] = weights_[i] * model_.aspects[particles_[i].aspect].likelihood(z);
    if (!pose_likelihood.empty()) w[i] *= pose_likelihood[i];
    total += w[i];
  }
  if (!(total > 0)) return false;  // no particle explains z: keep the prediction (as the exact filter does)
  for (double& x : w) x /= total;
  weights_ = std::move(w);
  min_ess_ = std::min(min_ess_, effective_sample_size());
  if (effective_sample_size() < options_.resample_below * double(particles_.size())) resample();
  update_belief();
  return true;
}

double ParticleFilter::effective_sample_size() const {
  double s = 0;
  for (double w : weights_) s += w * w;
  return s > 0 ? 1.0 / s : 0.0;
}

// Systematic resampling: one uniform offset, N evenly spaced pointers through the CDF.
void ParticleFilter::resample() {
  const std::size_t n = particles_.size();
  std::vector<Particle> next(n);
  const double step = 1.0 / double(n);
  double u = std::uniform_real_distribution<double>(0.0, step)(rng_);
  double cdf = weights_[0];
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (u > cdf && i + 1 < n) cdf += weights_[++i];
    next[k] = particles_[i];
    u += step;
  }
  particles_ = std::move(next);
  weights_.assign(n, step);
  ++resamplings_;
}

std::optional<PoseEstimate> ParticleFilter::pose() const {
  if (!tracking_pose_) return std::nullopt;
  PoseEstimate e;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    for (int k = 0; k < 2; ++k) e.mean[k] += weights_[i] * particles_[i].xy[k];
  for (std::size_t i = 0; i < particles_.size(); ++i)
    for (int k = 0; k < 2; ++k) e.sd[k] += weights_[i] * std::pow(particles_[i].xy[k] - e.mean[k], 2);
  for (double& v : e.sd) v = std::sqrt(v);
  return e;
}

void ParticleFilter::update_belief() {
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(Eigen::Index(model_.num_objects()), Eigen::Index(model_.num_aspects()));
  for (std::size_t i = 0; i < particles_.size(); ++i)
    p(Eigen::Index(particles_[i].object), Eigen::Index(particles_[i].aspect)) += weights_[i];
  belief_ = Belief(std::move(p));
}

}  // namespace aspectlab
