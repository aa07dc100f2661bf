// Alpha vectors (core/pomdp/policy.hpp): round_down gives the largest float not above the double,
// so a vector stored in single precision never rises above the computed one; highest_dot finds
// what a loop of AlphaVector::dot would, to the bit.
#include "core/pomdp/policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace aspectlab::pomdp {
namespace {

// round_down(v) is at most v, and the next float up from it is above v.
void expect_largest_float_not_above(double v) {
  const float r = round_down(v);
  EXPECT_LE(double(r), v) << "v = " << v;
  EXPECT_GT(double(std::nextafter(r, std::numeric_limits<float>::infinity())), v) << "v = " << v;
}

TEST(RoundDown, GivesTheLargestFloatNotAboveTheDouble) {
  constexpr float kMax = std::numeric_limits<float>::max(), kTiny = std::numeric_limits<float>::denorm_min();
  std::vector<double> edges = {0.0,
                               -0.0,
                               1.0,
                               -1.0,
                               0.1,
                               -0.1,
                               1e-45,
                               -1e-45,
                               1e-300,
                               -1e-300,
                               double(kTiny),
                               -double(kTiny),
                               double(kMax),
                               -double(kMax),
                               3.4e38,
                               -3.4e38,
                               double(kMax) * (1 + 1e-12),
                               -double(kMax) * (1 + 1e-12),
                               1e300,
                               -1e300};
  for (const double e : edges) expect_largest_float_not_above(e);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-160, 130);
  for (int i = 0; i < 200000; ++i) expect_largest_float_not_above(std::ldexp(mantissa(rng), exponent(rng)));
}

TEST(RoundDown, KeepsWhatAFloatHoldsExactlyAndTheInfinitiesAndNaN) {
  for (const float f : {0.0f, 1.0f, -2.5f, 1e-40f, -1e-40f, std::numeric_limits<float>::max()})
    EXPECT_EQ(round_down(double(f)), f);
  EXPECT_EQ(round_down(std::numeric_limits<double>::infinity()), std::numeric_limits<float>::infinity());
  EXPECT_EQ(round_down(-std::numeric_limits<double>::infinity()), -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(round_down(std::numeric_limits<double>::quiet_NaN())));
}

// Random vectors over 24 states, dense or on blocks of 6 (some of them not covered), with
// values drawn from few levels so that equal maxima come up.
std::vector<AlphaVector> some_vectors(std::mt19937_64& rng, std::size_t count) {
  constexpr int kStates = 24, kBlock = 6;
  std::uniform_int_distribution<int> level(-4, 4), kind(0, 2);
  std::vector<AlphaVector> out;
  for (std::size_t i = 0; i < count; ++i) {
    if (kind(rng) < 2) {
      AlphaVector::Values v(kStates);
      for (float& x : v) x = 0.25f * float(level(rng));
      out.emplace_back(std::move(v));
    } else {
      const std::vector<int> blocks = {0, 2, 3};
      AlphaVector::Values v(blocks.size() * kBlock);
      for (float& x : v) x = 0.25f * float(level(rng));
      out.emplace_back(kStates, kBlock, -2.0f, blocks, std::move(v));
    }
  }
  return out;
}

TEST(HighestDot, FindsTheFirstOfTheHighestAsALoopOfDotDoes) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> mass(0.0, 1.0);
  std::bernoulli_distribution held(0.4);
  for (int round = 0; round < 300; ++round) {
    const std::vector<AlphaVector> alphas = some_vectors(rng, std::size_t(round % 23));
    SparseVector b;
    for (int s = 0; s < 24; ++s)
      if (held(rng)) {
        b.index.push_back(s);
        b.value.push_back(round % 5 == 0 ? 0.125 : mass(rng));  // equal masses: equal sums
      }
    for (const double above : {-std::numeric_limits<double>::infinity(), 0.0}) {
      HighestDot expected{alphas.size(), above};
      for (std::size_t i = 0; i < alphas.size(); ++i)
        if (const double v = alphas[i].dot(b); v > expected.value) expected = {i, v};
      const HighestDot got = highest_dot(alphas.data(), alphas.size(), b, above);
      EXPECT_EQ(got.offset, expected.offset) << "round " << round << ", above " << above;
      EXPECT_EQ(got.value, expected.value) << "round " << round << ", above " << above;  // to the bit
    }
  }
}

}  // namespace
}  // namespace aspectlab::pomdp
