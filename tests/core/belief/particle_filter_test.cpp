// The particle filter against the exact filter on the discrete two-box model: with a fixed seed,
// every step's P(object) and P(aspect) agree within the sampling error of N particles.
#include "core/belief/particle_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/belief/bayes_filter.hpp"
#include "core/model/model_json.hpp"
#include "core/world/model_world.hpp"

namespace aspectlab {
namespace {

const ObjectModel& two_boxes() {
  static const ObjectModel m = load_model(std::string(ASPECTLAB_SOURCE_DIR) + "/data/models/two-boxes.json");
  return m;
}

TEST(ParticleFilter, AgreesWithTheExactFilterWithinSamplingError) {
  const ObjectModel& m = two_boxes();
  const std::size_t n = 2000;
  const int filters = 40;
  ModelWorld world(m);
  Rng actions(7);
  int compared = 0;
  double worst = 0;
  for (std::uint64_t trial = 1; trial <= 10; ++trial) {
    // One trajectory of actions and observations from the model world...
    world.reset({}, trial);
    std::vector<std::pair<std::optional<std::size_t>, Observation>> steps{{std::nullopt, world.observe()}};
    for (int k = 0; k < 6; ++k) {
      const std::size_t a = std::uniform_int_distribution<std::size_t>(0, m.num_actions() - 1)(actions);
      steps.push_back({a, world.execute(a)});
    }
    // ...filtered exactly, and by 40 independently seeded particle filters.
    BayesFilter exact(m);
    std::vector<ParticleFilter> pfs;
    for (int f = 0; f < filters; ++f) {
      pfs.emplace_back(m, ParticleFilterOptions{n, 0.5});
      pfs.back().seed(trial * 1000 + std::uint64_t(f));
      pfs.back().reset();
    }
    for (const auto& [action, z] : steps) {
      if (action) exact.predict(*action);
      const bool explained = exact.correct(z);
      Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(exact.belief().p().rows(), exact.belief().p().cols());
      Eigen::MatrixXd square = mean;
      for (ParticleFilter& pf : pfs) {
        if (action) pf.predict(*action);
        EXPECT_EQ(pf.correct(z), explained);
        mean += pf.belief().p() / filters;
        square += pf.belief().p().cwiseProduct(pf.belief().p()) / filters;
      }
      // Unbiased: the filters' mean belief sits within 5 standard errors of the mean of the
      // exact posterior (the standard error measured from the filters' own spread).
      const Eigen::MatrixXd spread = (square - mean.cwiseProduct(mean)).cwiseMax(0).cwiseSqrt();
      for (Eigen::Index i = 0; i < mean.size(); ++i) {
        const double tolerance = 5 * spread(i) / std::sqrt(double(filters)) + 2.0 / double(n);
        EXPECT_NEAR(mean(i), exact.belief().p()(i), tolerance) << "trial " << trial;
        worst = std::max(worst, std::abs(mean(i) - exact.belief().p()(i)));
        ++compared;
      }
      // And each filter alone is within its own sampling error: the error of a weighted sample
      // goes with its effective size, and each resampling adds its own variance (drift between
      // hypotheses the data do not tell apart): se = sqrt((1 + r) p (1 - p) / ESS).
      for (const ParticleFilter& pf : pfs) {
        const Eigen::VectorXd po = pf.belief().objects(), eo = exact.belief().objects();
        for (Eigen::Index o = 0; o < eo.size(); ++o) {
          const double se = std::sqrt((1.0 + pf.resamplings()) * std::max(eo(o) * (1 - eo(o)), 1e-4) /
                                      pf.min_effective_sample_size());
          EXPECT_NEAR(po(o), eo(o), 5 * se) << "trial " << trial;
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);
  ::testing::Test::RecordProperty("worst_mean_error_1e4", int(worst * 1e4));
}

TEST(ParticleFilter, ReplaysFromItsSeedAndResamplesOnlyWhenTheEffectiveSizeFalls) {
  const ObjectModel& m = two_boxes();
  const auto run = [&](std::uint64_t s) {
    ParticleFilter pf(m, {500, 0.5});
    pf.seed(s);
    pf.reset();
    EXPECT_NEAR(pf.effective_sample_size(), 500, 1e-6);
    pf.predict(*m.find_program("PULL"));
    Observation z;
    z.readings = {{*m.find_program("TRACK-tag4"), Gamma::Plus}};
    pf.correct(z);
    EXPECT_GE(pf.effective_sample_size(), 0.5 * 500 * 0.999);  // resampled back to full size if it fell
    return pf.belief().p();
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(ParticleFilter, AnObservationNoParticleExplainsLeavesThePrediction) {
  ObjectModel m = two_boxes();
  for (auto& a : m.aspects) a.p_plus[0] = 0.0;  // TRACK-tag1 can never read +
  ParticleFilter pf(m, {200, 0.5});
  pf.reset();
  const Eigen::MatrixXd before = pf.belief().p();
  Observation z;
  z.readings = {{0, Gamma::Plus}};
  EXPECT_FALSE(pf.correct(z));
  EXPECT_EQ(pf.belief().p(), before);
}

// Where observations measure position, the particles track it: a measured object standing
// still is pinned down as the measurements add up (sd near σ/√k); a manual action may move it,
// so its estimate widens until the next measurement; and it follows when the object moved.
TEST(ParticleFilter, TracksTheObjectsPositionWhereObservationsMeasureIt) {
  const ObjectModel& m = two_boxes();
  ParticleFilterOptions o;
  o.position_sigma = 0.03;
  ParticleFilter f(m, o);
  f.seed(5);
  f.reset();
  EXPECT_FALSE(f.pose());
  Rng noise(9);
  std::normal_distribution<double> n(0.0, 0.03);
  const auto measured = [&](double x, double y) {
    Observation z;
    z.object_xy = std::array<double, 2>{x + n(noise), y + n(noise)};
    return z;
  };
  const std::size_t look = *m.find_program("TRACK-tag1"), pull = *m.find_program("PULL");
  f.correct(measured(0.10, 0.60));
  for (int k = 0; k < 8; ++k) {
    f.predict(look);
    f.correct(measured(0.10, 0.60));
  }
  const PoseEstimate still = *f.pose();
  EXPECT_NEAR(still.mean[0], 0.10, 0.03);
  EXPECT_NEAR(still.mean[1], 0.60, 0.03);
  EXPECT_LT(still.sd[0], 0.02);
  f.predict(pull);
  EXPECT_GT(f.pose()->sd[1], still.sd[1] + 0.02);  // a manual action may have moved it
  for (int k = 0; k < 6; ++k) {
    f.correct(measured(0.10, 0.52));  // it did: 8 cm nearer
    f.predict(look);
  }
  EXPECT_NEAR(f.pose()->mean[1], 0.52, 0.03);
}

}  // namespace
}  // namespace aspectlab
