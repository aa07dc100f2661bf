// Aspect learning recovers the aspects of a model it sampled from: a hand-built model with four
// aspects over six visual programs and one action that cycles them; records drawn from it by
// ModelWorld; EM with BIC must find four aspects whose p(γ|x) match, and the cycle.
#include "core/model/aspect_learning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/belief/bayes_filter.hpp"
#include "core/world/model_world.hpp"

namespace aspectlab {
namespace {

// One episode of `object` in `world` (reset before): its first observation, then `actions` runs
// of `action`, each recorded as the learner takes them, labelled with the region presented in.
void record_episode(ModelWorld& world, std::size_t num_programs, std::size_t object, int episode, std::size_t action,
                    int actions, std::vector<InteractionRecord>& records, const std::string& presented = "") {
  const auto add = [&](const Observation& z, std::optional<std::size_t> taken) {
    InteractionRecord r{object, episode, taken, std::vector<int>(num_programs, -1), presented};
    for (const Reading& reading : z.readings) r.gamma[reading.program] = reading.gamma == Gamma::Plus;
    records.push_back(std::move(r));
  };
  add(world.observe(), std::nullopt);
  for (int k = 0; k < actions; ++k) add(world.execute(action), action);
}

ObjectModel four_aspects() {
  ObjectModel m;
  m.name = "cycle";
  for (int j = 0; j < 6; ++j) m.programs.push_back({"TRACK-f" + std::to_string(j), ProgramKind::Visual});
  m.programs.push_back({"TURN", ProgramKind::Manual});
  const int patterns[4][6] = {{1, 1, 0, 0, 0, 0}, {0, 1, 1, 0, 0, 1}, {0, 0, 0, 1, 1, 0}, {1, 0, 0, 0, 1, 1}};
  for (int x = 0; x < 4; ++x) {
    Aspect a{"a" + std::to_string(x), {}};
    for (int j = 0; j < 6; ++j) a.p_plus.push_back(patterns[x][j] ? 0.95 : 0.05);
    a.p_plus.push_back(0.9);  // TURN succeeds
    m.aspects.push_back(a);
  }
  ObjectClass o{"thing", {0.25, 0.25, 0.25, 0.25}, {}};
  o.transition.assign(7, std::vector<TransitionRow>(4));
  for (std::size_t a = 0; a < 7; ++a)
    for (std::size_t x = 0; x < 4; ++x)
      o.transition[a][x] = a == 6 ? TransitionRow{{(x + 1) % 4, 0.9}, {x, 0.1}} : TransitionRow{{x, 1.0}};
  m.objects.push_back(o);
  return m;
}

TEST(AspectLearning, RecoversTheAspectsOfAModelItSampledFrom) {
  const ObjectModel truth = four_aspects();
  ModelWorld world(truth);
  std::vector<InteractionRecord> records;
  for (int e = 0; e < 200; ++e) {  // 1200 records, ~300 an aspect: a standard error near 0.013
    world.reset({}, std::uint64_t(e + 1));
    record_episode(world, truth.num_programs(), 0, e, 6, 5, records);
  }
  AspectLearningOptions o;
  o.max_aspects = 8;
  const LearnedModel learned = learn_object_model("cycle-learned", truth.programs, {"thing"}, records, o);
  ASSERT_EQ(learned.aspects, 4);
  // Each true aspect has a learned one with the same program pattern, probabilities within 0.08.
  for (const Aspect& t : truth.aspects) {
    double best = 1e9;
    for (std::size_t x = 0; x < learned.model.aspects.size(); ++x) {
      double d = 0;
      for (std::size_t j = 0; j < 6; ++j) d = std::max(d, std::abs(learned.model.aspects[x].p_plus[j] - t.p_plus[j]));
      best = std::min(best, d);
    }
    EXPECT_LT(best, 0.08) << t.name;
  }
  // The learned transitions of TURN put most mass off the diagonal (the cycle moves), and the
  // learned model is a valid model: rows sum to 1.
  for (std::size_t x = 0; x < 4; ++x) {
    double stay = 0, sum = 0;
    for (const Successor& s : learned.model.objects[0].transition[6][x]) {
      sum += s.p;
      if (s.aspect == x) stay = s.p;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_LT(stay, 0.3);
  }
  EXPECT_EQ(learned.bic_by_k.size(), 7u);
}

// Two objects that look alike; A lies in reach half the time, where GRASP holds it, B never does;
// held, the hand hides the object (LOOK reads '-'). "In reach" and "far" read the same before a
// grasp, so no emission tells them apart: only what GRASP does from them. A learner that keeps
// them one aspect must believe a grasp that failed may yet succeed, and every further failure
// then counts against A; split by outcome, a second failure says nothing new, as it should.
ObjectModel reach_model() {
  ObjectModel m;
  m.name = "reach";
  m.programs = {{"LOOK", ProgramKind::Visual}, {"GRASP", ProgramKind::Manual}};
  m.aspects = {{"reach", {0.95, 0.95}}, {"far", {0.95, 0.05}}, {"held", {0.05, 0.95}}};
  const auto object = [](std::string name, std::vector<double> prior) {
    ObjectClass o{std::move(name), std::move(prior), {}};
    o.transition.assign(2, std::vector<TransitionRow>(3));
    for (std::size_t x = 0; x < 3; ++x) o.transition[0][x] = {{x, 1.0}};
    o.transition[1][0] = {{2, 0.95}, {0, 0.05}};
    o.transition[1][1] = {{1, 1.0}};
    o.transition[1][2] = {{2, 1.0}};
    return o;
  };
  m.objects = {object("A", {0.5, 0.5, 0}), object("B", {0, 1, 0})};
  return m;
}

TEST(AspectLearning, SplitsAnAspectWhoseActionHasTwoOutcomes) {
  const ObjectModel truth = reach_model();
  ModelWorld world(truth);
  std::vector<InteractionRecord> records;
  for (int e = 0; e < 300; ++e) {
    world.reset({std::size_t(e % 2), std::nullopt}, std::uint64_t(e + 1));
    record_episode(world, 2, std::size_t(e % 2), e, 1, 3, records);
  }
  const LearnedModel learned = learn_object_model("reach-learned", truth.programs, {"A", "B"}, records, {});
  EXPECT_GE(learned.aspects, 3);

  BayesFilter filter(learned.model);
  const Observation look{{{0, Gamma::Plus}}}, failed{{{0, Gamma::Plus}, {1, Gamma::Minus}}};
  filter.correct(look);
  const double before = filter.belief().objects()(0);
  filter.predict(1);
  filter.correct(failed);
  const double after_one = filter.belief().objects()(0);
  filter.predict(1);
  filter.correct(failed);
  const double after_two = filter.belief().objects()(0);
  EXPECT_NEAR(before, 0.5, 0.05);
  EXPECT_NEAR(after_one, 1.0 / 3.0, 0.06);  // the truth: P(A far) / P(far) = 0.25 / 0.75
  EXPECT_NEAR(after_two, after_one, 0.03);  // a far object stays far
}

// The same two objects, each episode labelled with where A stood ("near": in reach, "far"): the
// two starts look alike, so only what the episode went on to show (GRASP holding or not) can
// put each region's prior on the right aspects.
TEST(AspectLearning, LearnsAPriorForEachRegionThePresentationsWereIn) {
  const ObjectModel truth = reach_model();
  ModelWorld world(truth);
  std::vector<InteractionRecord> records;
  for (int e = 0; e < 300; ++e) {
    world.reset({std::size_t(e % 2), std::nullopt}, std::uint64_t(e + 1));
    const std::string region = world.true_aspect() == "reach" ? "near" : "far";
    record_episode(world, 2, std::size_t(e % 2), e, 1, 3, records, region);
  }
  const LearnedModel learned = learn_object_model("reach-learned", truth.programs, {"A", "B"}, records, {});
  const ObjectModel& m = learned.model;
  ASSERT_EQ(m.objects[0].prior_when_presented.size(), 2u);
  ASSERT_EQ(m.objects[1].prior_when_presented.size(), 1u);  // B was only ever far
  // P(GRASP holds | presented in r) under the region's prior: the truth is 0.95 near, 0 far.
  const auto grasp_holds = [&](const std::string& region) {
    const std::vector<double>& prior = m.objects[0].prior_when_presented.at(region);
    double p = 0;
    for (std::size_t x = 0; x < m.num_aspects(); ++x)
      for (const Successor& s : m.successors(0, 1, x)) p += prior[x] * s.p * m.aspects[s.aspect].p_plus[1];
    return p;
  };
  EXPECT_GT(grasp_holds("near"), 0.85);
  EXPECT_LT(grasp_holds("far"), 0.15);
  EXPECT_EQ(presented_in(m, "near").objects[1].prior, m.objects[1].prior);  // B, never near, keeps its one prior
  // No episode began held (LOOK '-'): the smoothing's pseudo-count is 0.5 in all, spread over the
  // aspects, so against B's 150 episodes a held aspect keeps 0.5 / 3 / 150.5 of its far prior
  // (0.5 an aspect gave 0.0033, and with 20 aspects a tenth of the prior went to aspects never seen).
  double held = 0;
  for (std::size_t x = 0; x < m.num_aspects(); ++x)
    if (m.aspects[x].p_plus[0] < 0.5) held += m.objects[1].prior_when_presented.at("far")[x];
  EXPECT_LT(held, 0.002);
}

}  // namespace
}  // namespace aspectlab
