#include "core/experiment/information_tally.hpp"

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"

namespace aspectlab {
namespace {

Step step(std::optional<std::size_t> action, const Belief& b) {
  Step s;
  s.action = action;
  s.belief = b;
  return s;
}

TEST(InformationTally, CountsActionsThatToldNothingAndTheLongestRunOfThem) {
  const ObjectModel m = testing::probe_model();
  const std::size_t probe = 1, wave = 2;
  const Belief prior = Belief::prior(m);
  InformationTally t(m);
  t.begin_trial();
  t.on_step(step(std::nullopt, prior));  // the first observation: no action
  t.on_step(step(wave, prior));
  t.on_step(step(wave, prior));
  t.on_step(step(probe, prior));  // PROBE at the prior: 1 - H(0.95) bits
  t.on_step(step(wave, prior));
  t.begin_trial();
  t.on_step(step(std::nullopt, prior));
  t.on_step(step(wave, prior));
  EXPECT_EQ(t.actions(), 5);
  EXPECT_EQ(t.uninformative_actions(), 4);
  EXPECT_EQ(t.longest_uninformative_run(), 2);  // runs do not carry over from one trial to the next
  // Once the object is known, even PROBE tells nothing.
  Belief known = prior;
  known.p() << 1, 0, 0, 0;
  t.begin_trial();
  t.on_step(step(std::nullopt, known));
  t.on_step(step(probe, known));
  EXPECT_EQ(t.uninformative_actions(), 5);
  EXPECT_EQ(t.to_json()["longest_uninformative_run"], 2);
}

}  // namespace
}  // namespace aspectlab
