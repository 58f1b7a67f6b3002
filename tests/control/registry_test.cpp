// Every control block builds from its registered example and documents its
// ports and parameters (what `pheagle help TYPE` prints).
#include <gtest/gtest.h>

#include "app/all_blocks.h"
#include "control_test_util.h"

namespace pheagle::test {
namespace {

const char* const kControlTypes[] = {
    "constant",  "gain",     "sum",      "product",   "saturation", "dead_band",
    "rate_limit", "unit_delay", "transport_delay", "pid", "lead_lag", "washout",
    "low_pass",  "switch",   "lookup_1d", "lookup_2d", "mux",        "demux"};

TEST(ControlRegistry, EveryTypeBuildsFromItsExampleAndIsDocumented) {
  for (const char* name : kControlTypes) {
    const BlockType* t = all_blocks().find(name);
    ASSERT_NE(t, nullptr) << name;
    EXPECT_EQ(t->category, "control") << name;
    EXPECT_FALSE(t->summary.empty()) << name;
    EXPECT_FALSE(t->equations.empty()) << name;
    std::unique_ptr<Block> b;
    ASSERT_NO_THROW(b = make_block(name, "example", t->example)) << name << ":\n" << t->example;
    EXPECT_EQ(b->type(), name);
    EXPECT_FALSE(b->outputs().empty()) << name;
    for (const auto& p : b->inputs()) EXPECT_FALSE(p.doc.empty()) << name << "." << p.name;
    for (const auto& p : b->outputs()) EXPECT_FALSE(p.doc.empty()) << name << "." << p.name;
    for (const auto& p : b->params()) EXPECT_FALSE(p.doc.empty()) << name << " param " << p.name;
  }
}

TEST(ControlRegistry, UnknownKeysAreRejected) {
  const BlockType* t = all_blocks().find("gain");
  Config c = Config::parse("k = 1.0\ngian = 2.0\n", "test.toml");
  auto b = t->make("g", c, LoadContext{});
  try {
    c.check_all_used();
    FAIL() << "a misspelt key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gian"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.toml:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pheagle::test
