#include "core/belief/bayes_filter.hpp"

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"

namespace aspectlab {
namespace {

Observation z(std::initializer_list<std::pair<std::size_t, Gamma>> r) {
  Observation o;
  for (auto [p, g] : r) o.readings.push_back({p, g});
  return o;
}

constexpr std::size_t SEE = 0, PUSH = 1, A = 0, B = 1, X0 = 0, X1 = 1;

TEST(BayesFilter, PriorIsUniformOverObjectsTimesAspectPrior) {
  const ObjectModel m = testing::tiny_model();
  BayesFilter f(m);
  EXPECT_DOUBLE_EQ(f.belief()(A, X0), 0.5);
  EXPECT_DOUBLE_EQ(f.belief()(A, X1), 0.0);
  EXPECT_DOUBLE_EQ(f.belief()(B, X0), 0.25);
  EXPECT_DOUBLE_EQ(f.belief()(B, X1), 0.25);
}

TEST(BayesFilter, MatchesAHandComputedPosterior) {
  const ObjectModel m = testing::tiny_model();
  BayesFilter f(m);

  // Correct with SEE+: weights 0.5*0.9, 0.25*0.9, 0.25*0.2, normalised by 0.725 (Eq. 4.2).
  ASSERT_TRUE(f.correct(z({{SEE, Gamma::Plus}})));
  const double a0 = 0.45 / 0.725, b0 = 0.225 / 0.725, b1 = 0.05 / 0.725;
  EXPECT_NEAR(f.belief()(A, X0), a0, 1e-12);
  EXPECT_NEAR(f.belief()(B, X0), b0, 1e-12);
  EXPECT_NEAR(f.belief()(B, X1), b1, 1e-12);

  // Predict through PUSH (Eq. 4.1): A moves x0 -> x1 with 0.6; B's x1 falls back to x0.
  f.predict(PUSH);
  EXPECT_NEAR(f.belief()(A, X0), 0.4 * a0, 1e-12);
  EXPECT_NEAR(f.belief()(A, X1), 0.6 * a0, 1e-12);
  EXPECT_NEAR(f.belief()(B, X0), b0 + b1, 1e-12);
  EXPECT_NEAR(f.belief()(B, X1), 0.0, 1e-12);

  // Correct with SEE-, PUSH+: likelihoods x0 0.1*0.5, x1 0.8*0.5.
  ASSERT_TRUE(f.correct(z({{SEE, Gamma::Minus}, {PUSH, Gamma::Plus}})));
  const double u_a0 = 0.4 * a0 * 0.05, u_a1 = 0.6 * a0 * 0.4, u_b0 = (b0 + b1) * 0.05;
  const double eta = 1.0 / (u_a0 + u_a1 + u_b0);
  EXPECT_NEAR(f.belief()(A, X0), u_a0 * eta, 1e-12);
  EXPECT_NEAR(f.belief()(A, X1), u_a1 * eta, 1e-12);
  EXPECT_NEAR(f.belief()(B, X0), u_b0 * eta, 1e-12);
  EXPECT_NEAR(f.belief().objects()[A], (u_a0 + u_a1) * eta, 1e-12);
  EXPECT_NEAR(f.belief().p().sum(), 1.0, 1e-12);
}

TEST(BayesFilter, AnImpossibleObservationLeavesTheBeliefAsPredicted) {
  nlohmann::json j = testing::tiny_model_json();
  j["aspects"][0]["p_plus"]["SEE"] = 1.0;
  j["aspects"][1]["p_plus"]["SEE"] = 1.0;
  const ObjectModel m = model_from_json(j, "certain");
  BayesFilter f(m);
  const Belief before = f.belief();
  EXPECT_FALSE(f.correct(z({{SEE, Gamma::Minus}})));
  EXPECT_TRUE(f.belief().p().isApprox(before.p()));
}

TEST(BayesFilter, ResetReturnsToThePrior) {
  const ObjectModel m = testing::tiny_model();
  BayesFilter f(m);
  f.correct(z({{SEE, Gamma::Minus}}));
  f.reset();
  EXPECT_TRUE(f.belief().p().isApprox(Belief::prior(m).p()));
}

}  // namespace
}  // namespace aspectlab
