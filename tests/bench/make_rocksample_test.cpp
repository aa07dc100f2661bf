// bench/make_rocksample.py writes RockSample as the shared files define it: with the shared
// RockSample[4,4]'s rocks and start, the generated file is the same model, entry for entry.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../support/pomdp_files.hpp"
#include "core/pomdp/pomdp_format.hpp"

namespace aspectlab::pomdp {
namespace {

std::filesystem::path generate(const std::string& arguments, const std::string& name) {
  const auto out = std::filesystem::temp_directory_path() / name;
  const std::string command = std::string("python3 ") + ASPECTLAB_SOURCE_DIR + "/bench/make_rocksample.py " +
                              arguments + " --out " + out.string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

TEST(MakeRockSample, WithTheSharedRocksItWritesTheSharedRockSample44) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  const Pomdp shared = load_pomdp(testing::pomdp_benchmarks() / "RockSample_4_4.pomdp");
  const auto file = generate("4 4 --rocks 3,1 2,1 1,3 1,0 --start 0,2", "aspectlab_rocksample_4_4.pomdp");
  const Pomdp made = load_pomdp(file);
  std::filesystem::remove(file);
  ASSERT_EQ(made.num_states, shared.num_states);
  ASSERT_EQ(made.num_actions, shared.num_actions);
  ASSERT_EQ(made.num_observations, shared.num_observations);
  EXPECT_EQ(made.discount, shared.discount);
  EXPECT_EQ(made.action_names, shared.action_names);
  EXPECT_EQ(made.observation_names, shared.observation_names);
  for (int a = 0; a < shared.num_actions; ++a) {
    SCOPED_TRACE(shared.action_names[std::size_t(a)]);
    EXPECT_EQ(made.T[std::size_t(a)], shared.T[std::size_t(a)]);
    EXPECT_EQ(made.Z[std::size_t(a)], shared.Z[std::size_t(a)]);
  }
  EXPECT_EQ(made.R, shared.R);
  EXPECT_EQ(made.initial, shared.initial);
}

TEST(MakeRockSample, DrawnRocksAreSeededAndTheModelIsWellFormed) {
  const auto first = generate("5 3 --seed 7", "aspectlab_rocksample_5_3_a.pomdp");
  const auto second = generate("5 3 --seed 7", "aspectlab_rocksample_5_3_b.pomdp");
  const Pomdp a = load_pomdp(first), b = load_pomdp(second);
  std::filesystem::remove(first);
  std::filesystem::remove(second);
  EXPECT_EQ(a.num_states, 5 * 5 * 8 + 1);
  EXPECT_EQ(a.num_actions, 4 + 3 + 1);
  EXPECT_EQ(a.T, b.T);
  EXPECT_EQ(a.Z, b.Z);
  EXPECT_EQ(a.R, b.R);
  EXPECT_DOUBLE_EQ(a.initial.sum(), 1.0);
  EXPECT_EQ((a.initial.array() > 0).count(), 8);  // one cell, every rock combination
}

}  // namespace
}  // namespace aspectlab::pomdp
