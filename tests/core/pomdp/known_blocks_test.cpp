// Finding the part of a flat model the agent always knows (core/pomdp/known_blocks.hpp): on a
// model made to factor, on POMDPX files whose fully observed variables say where the blocks are,
// and on models that do not factor (Tiger, the lab's recognition task).
#include "core/pomdp/known_blocks.hpp"

#include <gtest/gtest.h>

#include "../../support/pomdp_files.hpp"
#include "../../support/tiny_model.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/object_pomdp.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "core/pomdp/pomdpx_format.hpp"

namespace aspectlab::pomdp {
namespace {

TEST(KnownBlocks, TheRoomOfAModelMadeToFactorIsFound) {
  const Pomdp m = parse_pomdp(testing::kRoomsPomdp, "rooms.pomdp");
  EXPECT_EQ(known_block_size(m), 2);
  EXPECT_TRUE(classes_stay_known(m, {0, 0, 1, 1}));
  EXPECT_FALSE(classes_stay_known(m, {0, 1, 0, 1}));  // the lamp is not known
}

// A move that may fail unseen, or a start in both rooms, leaves the room unknown.
TEST(KnownBlocks, AMoveThatMayFailUnseenOrAStartInBothRoomsUndoesIt) {
  const std::string failing = std::string(testing::kRoomsPomdp) + "T: move : 0 : 2 0.5\nT: move : 0 : 0 0.5\n";
  EXPECT_EQ(known_block_size(parse_pomdp(failing, "failing.pomdp")), std::nullopt);
  std::string both = testing::kRoomsPomdp;
  both.replace(both.find("start: 0.5 0.5 0 0"), 18, "start: 0.5 0 0.5 0");
  EXPECT_EQ(known_block_size(parse_pomdp(both, "both.pomdp")), std::nullopt);
}

TEST(KnownBlocks, TigerDoesNotFactor) {
  EXPECT_EQ(known_block_size(parse_pomdp(testing::kTigerPomdp, "tiger.pomdp")), std::nullopt);
}

// What POMDPX's fullyObs declares, the model bears out: the robot's position stays known.
TEST(KnownBlocks, RockSampleFromPomdpxKeepsItsPositionKnown) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  const FactoredPomdp f = load_pomdpx(testing::pomdpx_benchmarks() / "RockSample_7_8.pomdpx");
  ASSERT_EQ(f.pomdp.block_size, 256);
  std::vector<int> position(std::size_t(f.pomdp.num_states));
  for (int s = 0; s < f.pomdp.num_states; ++s) position[std::size_t(s)] = s / 256;
  EXPECT_TRUE(classes_stay_known(f.pomdp, position));
  EXPECT_EQ(known_block_size(f.pomdp), 256);  // the rocks are not known: no smaller block
}

// The lab's recognition and goal tasks have no known part: the object is what it asks, and the aspect is
// not kept known by the readings either, even from a start that knows it (a reading after an
// action can come from more than one aspect).
TEST(KnownBlocks, TheLabsRecognitionAndGoalTasksHaveNoKnownPart) {
  for (const char* file : {"data/models/two-boxes.json", "data/models/mallet.json", "data/models/four-objects.json"}) {
    SCOPED_TRACE(file);
    const ObjectModel model = load_model(testing::source_path(file));
    const ObjectPomdp task = ObjectPomdp::recognition(model);
    const Pomdp& m = task.pomdp();
    EXPECT_EQ(known_block_size(m), std::nullopt);
    std::vector<int> aspect(std::size_t(m.num_states));
    for (int s = 0; s < m.num_states; ++s)
      aspect[std::size_t(s)] = s == task.sink() ? -1 : s % int(model.num_aspects());
    EXPECT_FALSE(classes_stay_known(m, aspect));  // b0 spreads over the aspects
    Pomdp known_start = m;
    known_start.initial.setZero();
    known_start.initial[task.state(0, 0)] = 1.0;
    EXPECT_FALSE(classes_stay_known(known_start, aspect));
    EXPECT_EQ(known_block_size(ObjectPomdp::goal(model, GoalSpec{}).pomdp()), std::nullopt);
  }
}

}  // namespace
}  // namespace aspectlab::pomdp
