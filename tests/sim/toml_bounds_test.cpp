// What reaches toml++ is bounded (issue 12, item 3): a dotted key of 50,000
// parts overflowed the stack in every TOML input. Now refused with the line
// and column, while ordinary TOML with dots and brackets in strings, floats
// and headers passes.
#include "sim/toml_bounds.h"

#include <gtest/gtest.h>

#include "sim/config.h"
#include "sim/input_error.h"

namespace pheagle {
namespace {

std::string error_of(std::string_view text) {
  try {
    check_toml_bounds(text, "t.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string dotted(int parts) {
  std::string k = "a";
  for (int i = 1; i < parts; ++i) k += ".a";
  return k;
}

TEST(TomlBounds, OrdinaryTomlPasses) {
  EXPECT_EQ(error_of("title = \"a.b.c.d [x] {y}\"\n[sim]\ndt_s = 0.01\nv = [1.5, 2.5, [3.5, {a.b = 4.5}]]\n"
                     "# comment with . . . . [[[[\n[blocks.pid.gains]\nkp = 1.0\n[[forest]]\nx.y.z = 'q.r.s'\n"
                     "m = \"\"\"\nmulti.line.\n[not a header]\n\"\"\"\n"),
            "");
  EXPECT_EQ(error_of(dotted(static_cast<int>(kMaxTomlKeyParts)) + " = 1\n"), "");
}

TEST(TomlBounds, ADeepDottedKeyIsRefusedWithItsPlace) {
  const std::string e = error_of("x = 1\n" + dotted(50000) + " = 1\n");
  EXPECT_NE(e.find("t.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 32 dotted parts"), std::string::npos) << e;
  EXPECT_NE(error_of("[" + dotted(100) + "]\n"), "");
  EXPECT_NE(error_of("x = {" + dotted(100) + " = 1}\n"), "");
}

TEST(TomlBounds, DeepNestingAndLongKeysAreRefused) {
  EXPECT_NE(error_of("x = " + std::string(1000, '[') + std::string(1000, ']') + "\n").find("nested at most"),
            std::string::npos);
  // exactly the limit: fine
  EXPECT_EQ(error_of("x = " + std::string(kMaxTomlNesting, '[') + std::string(kMaxTomlNesting, ']') + "\n"), "");
  EXPECT_NE(error_of(std::string(kMaxTomlKeyChars + 1, 'k') + " = 1\n").find("characters"), std::string::npos);
  EXPECT_NE(error_of("\"" + std::string(kMaxTomlKeyChars + 1, 'k') + "\" = 1\n").find("characters"),
            std::string::npos);
}

TEST(TomlBounds, ConfigParseAndSetAreBoundedToo) {
  EXPECT_THROW(Config::parse(dotted(50000) + " = 1\n", "s.toml"), InputError);
  Config c = Config::parse("[sim]\ndt_s = 0.01\n", "s.toml");
  EXPECT_THROW(c.set_from_text("sim.x", std::string(1000, '['), "--set"), InputError);
}

}  // namespace
}  // namespace pheagle
