// The linear family's registry entries: each type builds from the example its
// help prints, reads every key of it, and documents every port and parameter.
#include <gtest/gtest.h>

#include "app/all_blocks.h"
#include "sim/config.h"

namespace pheagle {
namespace {

TEST(LinearBlocks, EachTypeBuildsFromItsExampleAndDocumentsItself) {
  for (const char* type : {"state_space", "discrete_state_space", "transfer_function", "actuator", "kinematics"}) {
    SCOPED_TRACE(type);
    const BlockType* t = all_blocks().find(type);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->category, "linear");
    EXPECT_FALSE(t->summary.empty());
    EXPECT_FALSE(t->equations.empty());
    const Config cfg = Config::parse(t->example, std::string(type) + " example");
    std::unique_ptr<Block> b;
    ASSERT_NO_THROW(b = t->make("b", cfg, LoadContext{}));
    EXPECT_NO_THROW(cfg.check_all_used());
    EXPECT_EQ(b->type(), type);
    EXPECT_FALSE(b->inputs().empty());
    EXPECT_FALSE(b->outputs().empty());
    for (const auto& p : b->inputs()) EXPECT_FALSE(p.doc.empty()) << p.name;
    for (const auto& p : b->outputs()) EXPECT_FALSE(p.doc.empty()) << p.name;
    for (const auto& p : b->params()) EXPECT_FALSE(p.doc.empty()) << p.name;
  }
}

}  // namespace
}  // namespace pheagle
