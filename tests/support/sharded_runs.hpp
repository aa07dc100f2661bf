// What the sharding and sweep tests hold a merged experiment to: one unsharded run of the same
// batch, in the same store. Its findings equal the merge's (but for the experiment's id), and
// trial k of the merge (by place) is trial k of the run (in order): seed, result and steps.
#pragma once
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "db/store.hpp"

namespace aspectlab::testing {

inline nlohmann::json experiment_results(const std::string& where, std::int64_t id) {
  const CliRun r = run("experiment results " + std::to_string(id) + " --db '" + where + "' --json");
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// `batch` is the experiment and the options both ran with, e.g. "box-recognition --planner mi --trials 200".
inline void expect_the_unsharded_batch(const std::string& where, std::int64_t merged, const std::string& batch,
                                       int trials) {
  using nlohmann::json;
  const CliRun whole = run("experiment " + batch + " --db '" + where + "' --json");
  ASSERT_EQ(whole.status, 0) << whole.err;
  json expected = json::parse(whole.out);
  const json got = experiment_results(where, merged);
  EXPECT_EQ(got["status"], "SUCCEEDED");
  EXPECT_TRUE(got["shards"]["complete"].get<bool>()) << got["shards"].dump();
  json findings = got["findings"];
  ASSERT_TRUE(findings.is_object()) << got.dump();
  EXPECT_EQ(findings["experiment_id"], merged);
  const std::int64_t whole_id = expected["experiment_id"];
  findings.erase("experiment_id");
  expected.erase("experiment_id");
  EXPECT_EQ(findings, expected);
  db::Store s(where);
  const auto by_place = s.experiment_trials(merged);
  const auto in_order = s.experiment_trials(whole_id);
  ASSERT_EQ(by_place.size(), std::size_t(trials));
  ASSERT_EQ(in_order.size(), std::size_t(trials));
  for (int k = 0; k < trials; ++k) {
    const db::TrialRecord &a = by_place[std::size_t(k)], &b = in_order[std::size_t(k)];
    EXPECT_EQ(a.trial_index, k);
    EXPECT_EQ(a.status, db::RunStatus::Succeeded);
    EXPECT_EQ(a.root_seed, b.root_seed) << "trial " << k;
    EXPECT_EQ(a.result, b.result) << "trial " << k;
    EXPECT_EQ(a.step_count, b.step_count) << "trial " << k;
  }
}

}  // namespace aspectlab::testing
