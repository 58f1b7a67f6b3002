// Every registered block type documents itself and builds from its own
// example: `pheagle help` prints exactly what this test checks exists.
#include "app/all_blocks.h"
#include "sim/block_registry.h"

#include <gtest/gtest.h>

#include "app/scenario.h"

namespace pheagle {
namespace {

TEST(Registry, EveryBlockBuildsFromItsExampleAndDocumentsItself) {
  LoadContext load;
  load.aircraft_dir = default_aircraft_dir();
  load.scenario_dir = load.aircraft_dir;
  load.dt_s = 0.01;
  const auto all = all_blocks().all();
  ASSERT_GE(all.size(), 30u);
  for (const BlockType* t : all) {
    SCOPED_TRACE(t->type);
    EXPECT_FALSE(t->summary.empty());
    EXPECT_FALSE(t->equations.empty());
    EXPECT_FALSE(t->category.empty());
    const Config example = Config::parse(t->example, "example of " + t->type);
    std::unique_ptr<Block> b;
    ASSERT_NO_THROW(b = t->make("example", example, load));
    EXPECT_NO_THROW(example.check_all_used());  // the example uses only keys the block knows
    EXPECT_EQ(b->type().empty(), false);
    // A block gives outputs, or is a sink (a publisher) that takes inputs.
    EXPECT_TRUE(!b->outputs().empty() || !b->inputs().empty());
    for (const auto& p : b->inputs()) EXPECT_FALSE(p.doc.empty()) << "input " << p.name;
    for (const auto& p : b->outputs()) EXPECT_FALSE(p.doc.empty()) << "output " << p.name;
    for (const auto& p : b->params()) EXPECT_FALSE(p.doc.empty()) << "param " << p.name;
  }
}

TEST(Registry, TheFlightModelFamilyIsPresent) {
  for (const char* t : {"sixdof", "atmosphere", "state_space", "transfer_function", "kinematics",
                        "pid", "gain", "unit_delay", "transport_delay", "step", "chirp", "csv_replay"})
    EXPECT_NE(all_blocks().find(t), nullptr) << t;
}

}  // namespace
}  // namespace pheagle
