// Aspect learning recovers the aspects of a model it sampled from: a hand-built model with four
// aspects over six visual programs and one action that cycles them; records drawn from it by
// ModelWorld; EM with BIC must find four aspects whose p(γ|x) match, and the cycle.
#include "core/model/aspect_learning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/world/model_world.hpp"

namespace aspectlab {
namespace {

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
  const auto add = [&](const Observation& z, int episode, std::optional<std::size_t> action) {
    InteractionRecord r{0, episode, action, std::vector<int>(truth.num_programs(), -1)};
    for (const Reading& reading : z.readings) r.gamma[reading.program] = reading.gamma == Gamma::Plus;
    records.push_back(r);
  };
  for (int e = 0; e < 200; ++e) {  // 1200 records, ~300 an aspect: a standard error near 0.013
    world.reset({}, std::uint64_t(e + 1));
    add(world.observe(), e, std::nullopt);
    for (int k = 0; k < 5; ++k) add(world.execute(6), e, 6);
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

}  // namespace
}  // namespace aspectlab
