#include "core/world/model_world.hpp"

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"

namespace aspectlab {
namespace {

TEST(ModelWorld, TheSameSeedReplaysTheSameTrial) {
  const ObjectModel m = testing::tiny_model();
  auto run = [&](std::uint64_t seed) {
    ModelWorld w(m);
    w.reset({}, seed);
    std::vector<int> out = {int(w.true_object())};
    for (int i = 0; i < 30; ++i)
      for (const Reading& r : w.execute(1).readings) out.push_back(int(r.gamma));
    return out;
  };
  EXPECT_EQ(run(9), run(9));
  EXPECT_NE(run(9), run(10));
}

TEST(ModelWorld, ObservesTheVisualProgramsAndTheActionTaken) {
  const ObjectModel m = testing::tiny_model();
  ModelWorld w(m);
  w.reset({0, 0}, 1);
  ASSERT_EQ(w.observe().readings.size(), 1u);  // SEE only
  const Observation z = w.execute(1);          // PUSH: SEE and PUSH
  ASSERT_EQ(z.readings.size(), 2u);
  EXPECT_EQ(z.readings[0].program, 0u);
  EXPECT_EQ(z.readings[1].program, 1u);
}

TEST(ModelWorld, SamplesReadingsAndTransitionsWithTheModelsFrequencies) {
  const ObjectModel m = testing::tiny_model();
  ModelWorld w(m);
  constexpr int n = 20000;
  int see = 0, moved = 0;
  for (int i = 0; i < n; ++i) {
    w.reset({0, 0}, std::uint64_t(i));  // object A in x0
    see += w.observe().readings[0].gamma == Gamma::Plus;
    w.execute(1);
    moved += w.true_aspect() == "x1";
  }
  // Binomial standard deviations: sqrt(n p (1-p)) ~ 42 and ~ 69; allow 4 of them.
  EXPECT_NEAR(see, 0.9 * n, 4 * 42.5);
  EXPECT_NEAR(moved, 0.6 * n, 4 * 69.3);
}

TEST(ModelWorld, DrawsObjectAndAspectFromTheSeedWhenNotGiven) {
  const ObjectModel m = testing::tiny_model();
  ModelWorld w(m);
  int a = 0;
  for (int i = 0; i < 2000; ++i) {
    w.reset({}, std::uint64_t(i));
    a += w.true_object() == 0;
    if (w.true_object() == 0) EXPECT_EQ(w.true_aspect(), "x0");  // A's prior is all on x0
  }
  EXPECT_NEAR(a, 1000, 4 * 22.4);
}

}  // namespace
}  // namespace aspectlab
