#include "core/plan/information.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/model/model_json.hpp"

namespace aspectlab {
namespace {

double h2(double p) { return -p * std::log2(p) - (1 - p) * std::log2(1 - p); }

// Two states, one per object: (A, x0) and (B, x1), equally likely; one visual program SEE
// with p(+|x0) = 0.9 and p(+|x1) = 0.2.
ObjectModel two_state_model() {
  return model_from_json(nlohmann::json::parse(R"({
    "format": "aspectlab.model/1", "name": "two-state",
    "programs": [{"name": "SEE", "kind": "visual"}],
    "aspects": [{"name": "x0", "p_plus": {"SEE": 0.9}}, {"name": "x1", "p_plus": {"SEE": 0.2}}],
    "objects": [{"name": "A", "prior": {"x0": 1}}, {"name": "B", "prior": {"x1": 1}}]
  })"),
                         "two-state");
}

TEST(Entropy, InBits) {
  EXPECT_DOUBLE_EQ(entropy_bits(Eigen::Vector2d(0.5, 0.5)), 1.0);
  EXPECT_DOUBLE_EQ(entropy_bits(Eigen::Vector4d(0.25, 0.25, 0.25, 0.25)), 2.0);
  EXPECT_DOUBLE_EQ(entropy_bits(Eigen::Vector2d(1.0, 0.0)), 0.0);
}

TEST(OutcomeTable, EnumeratesEveryJointOutcome) {
  const ObjectModel m = two_state_model();
  OutcomeTable t(m, 0);
  ASSERT_EQ(t.likelihood().rows(), 2);
  EXPECT_DOUBLE_EQ(t.likelihood()(0, 0), 0.1);  // SEE- in x0
  EXPECT_DOUBLE_EQ(t.likelihood()(1, 0), 0.9);  // SEE+ in x0
  EXPECT_DOUBLE_EQ(t.likelihood()(1, 1), 0.2);
  EXPECT_EQ(t.outcome(1).readings.at(0).gamma, Gamma::Plus);
  // Columns are distributions over outcomes.
  EXPECT_NEAR(t.likelihood().colwise().sum().maxCoeff(), 1.0, 1e-12);
}

TEST(MutualInformation, MatchesAHandComputedTwoStateValue) {
  const ObjectModel m = two_state_model();
  const Belief b = Belief::prior(m);  // 0.5 / 0.5
  OutcomeTable t(m, 0);
  // I = H(z) - H(z|x): Pr(z=+) = 0.5*0.9 + 0.5*0.2 = 0.55 (Eq. 4.7).
  const double expected = h2(0.55) - 0.5 * h2(0.9) - 0.5 * h2(0.2);
  EXPECT_NEAR(expected, 0.397312, 1e-6);
  EXPECT_NEAR(mutual_information(t, b, InformationTarget::State), expected, 1e-12);
  // Objects and aspects are one-to-one here, so the object's information is the same.
  EXPECT_NEAR(mutual_information(t, b, InformationTarget::Object), expected, 1e-12);
}

TEST(MutualInformation, IsZeroWhenTheStateIsKnownOrTheProgramUninformative) {
  const ObjectModel m = two_state_model();
  OutcomeTable t(m, 0);
  Eigen::MatrixXd known(2, 2);
  known << 1, 0, 0, 0;
  EXPECT_NEAR(mutual_information(t, Belief(known), InformationTarget::State), 0.0, 1e-12);

  nlohmann::json j = model_to_json(m);
  j["aspects"][1]["p_plus"]["SEE"] = 0.9;  // both aspects look alike
  const ObjectModel same = model_from_json(j, "same");
  EXPECT_NEAR(mutual_information(OutcomeTable(same, 0), Belief::prior(same), InformationTarget::State), 0.0, 1e-12);
}

TEST(MutualInformation, ObjectTargetIgnoresInformationAboutTheAspectAlone) {
  // One object with two aspects: SEE tells the aspect, never the object.
  const ObjectModel m = model_from_json(nlohmann::json::parse(R"({
    "format": "aspectlab.model/1", "name": "one-object",
    "programs": [{"name": "SEE", "kind": "visual"}],
    "aspects": [{"name": "x0", "p_plus": {"SEE": 0.9}}, {"name": "x1", "p_plus": {"SEE": 0.2}}],
    "objects": [{"name": "A", "prior": {"x0": 0.5, "x1": 0.5}}]
  })"),
                                        "one-object");
  OutcomeTable t(m, 0);
  const Belief b = Belief::prior(m);
  EXPECT_GT(mutual_information(t, b, InformationTarget::State), 0.39);
  EXPECT_NEAR(mutual_information(t, b, InformationTarget::Object), 0.0, 1e-12);
}

}  // namespace
}  // namespace aspectlab
