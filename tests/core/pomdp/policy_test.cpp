// Storing a lower bound's entries in single precision (core/pomdp/policy.hpp): round_down gives
// the largest float not above the double, so a stored vector never rises above the computed one.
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

}  // namespace
}  // namespace aspectlab::pomdp
