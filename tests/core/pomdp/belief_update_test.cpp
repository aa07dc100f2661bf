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

}  // namespace
}  // namespace aspectlab::pomdp
