#include "core/pomdp/belief_update.hpp"

#include <gtest/gtest.h>

#include "tests/support/random_pomdp.hpp"

namespace aspectlab::pomdp {
namespace {

void expect_same(const std::vector<Successor>& a, const std::vector<Successor>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].observation, b[k].observation);
    EXPECT_EQ(a[k].probability, b[k].probability);
    EXPECT_EQ(a[k].belief, b[k].belief);
  }
}

TEST(BeliefUpdater, SuccessorsFilledFromSpareBeliefsAreTheFreshOnes) {
  const Pomdp m = random_pomdp(7, 40, 3, 5, 0.95);
  BeliefUpdater fresh(m), reused(m);
  // Spares of every size, holding stale entries, and an output holding an earlier answer.
  std::vector<SparseVector> spare(3);
  spare[0].index = {1, 2, 3};
  spare[0].value = {0.5, 0.25, 0.25};
  spare[1].index.assign(60, 9);
  spare[1].value.assign(60, 1.0);
  std::vector<Successor> out;
  SparseVector b = SparseVector::from_dense(m.initial);
  for (int step = 0; step < 6; ++step)
    for (int a = 0; a < m.num_actions; ++a) {
      const std::vector<Successor> want = fresh.successors(b, a);
      const std::size_t before = spare.size() + out.size();
      reused.successors(b, a, out, spare);
      expect_same(out, want);
      // What `out` held went to the spares, and the answer's beliefs came from them first.
      EXPECT_EQ(spare.size() + out.size(), std::max(before, out.size()));
      if (a == m.num_actions - 1 && !want.empty()) b = want.front().belief;
    }
}

// With a share to merge, the least likely observations, at most that share together, come last
// as one successor whose belief is their mixture; every other successor is the exact one.
TEST(BeliefUpdater, MergedSuccessorIsTheMixtureOfTheLeastLikelyObservations) {
  const Pomdp m = random_pomdp(11, 6, 3, 12, 0.95);
  BeliefUpdater up(m);
  std::vector<Successor> out;
  std::vector<SparseVector> spare;
  int merged_somewhere = 0;
  SparseVector b = SparseVector::from_dense(m.initial);
  for (const double share : {0.05, 0.2, 0.45})
    for (int a = 0; a < m.num_actions; ++a) {
      SCOPED_TRACE(::testing::Message() << "share " << share << ", action " << a);
      const std::vector<Successor> exact = up.successors(b, a);
      up.successors(b, a, out, spare, share);
      ASSERT_FALSE(out.empty());
      const bool merged = out.back().merged();
      merged_somewhere += merged;
      const std::size_t kept = out.size() - (merged ? 1 : 0);
      double least_kept = 1, mass_merged = 0;
      Eigen::VectorXd mixture = Eigen::VectorXd::Zero(m.num_states);
      std::size_t k = 0;
      for (const Successor& x : exact) {
        if (k < kept && out[k].observation == x.observation) {
          EXPECT_EQ(out[k].probability, x.probability);
          EXPECT_EQ(out[k].belief, x.belief);
          least_kept = std::min(least_kept, x.probability);
          ++k;
          continue;
        }
        ASSERT_TRUE(merged) << "observation " << x.observation << " is neither kept nor merged";
        EXPECT_LE(x.probability, least_kept + 1e-15) << "a merged observation is likelier than a kept one";
        mass_merged += x.probability;
        for (std::size_t i = 0; i < x.belief.size(); ++i)
          mixture[x.belief.index[i]] += x.probability * x.belief.value[i];
      }
      EXPECT_EQ(k, kept);
      if (!merged) continue;
      EXPECT_LE(mass_merged, share + 1e-12);
      EXPECT_NEAR(out.back().probability, mass_merged, 1e-12);
      EXPECT_GE(exact.size() - kept, 2u) << "one observation alone is not worth merging";
      const SparseVector& mix = out.back().belief;
      EXPECT_TRUE(std::is_sorted(mix.index.begin(), mix.index.end()));
      EXPECT_EQ(std::adjacent_find(mix.index.begin(), mix.index.end()), mix.index.end());
      for (std::size_t i = 0; i < mix.size(); ++i)
        EXPECT_NEAR(mix.value[i], mixture[mix.index[i]] / mass_merged, 1e-12);
    }
  EXPECT_GT(merged_somewhere, 3);
}

}  // namespace
}  // namespace aspectlab::pomdp
