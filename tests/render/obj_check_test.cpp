// A broken OBJ model is an input error with its file and line (issue 12,
// item 2): a face index past the vertex list was only a tinyobjloader
// warning, then a heap read out of bounds (ASan) or SIGSEGV in the chase view.
#include "render/obj_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/aircraft_model.h"
#include "sim/input_error.h"
#include "support/input_error_text.h"

namespace pheagle {
namespace {

std::string error_of(const std::string& text) {
  return testing::input_error_text([&] { check_obj_text(text, "m.obj"); });
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";

TEST(ObjCheck, GoodFacesPass) {
  EXPECT_EQ(error_of(kTriangle + "f 1 2 3\nf -3 -2 -1\nf 1/1 2/1 3/1\nf 1//1 2//1 3//1\nf 1/1/1 2/1/1 3/1/1\n"), "");
}

TEST(ObjCheck, TheShippedModelPasses) {
  EXPECT_NO_THROW(load_aircraft_model(default_aircraft_model_path()));
}

TEST(ObjCheck, AFaceIndexPastTheVerticesNamesItsLineAndColumn) {
  const std::string e = error_of(kTriangle + "f 1 2 3\nf 1 2 99\n");
  EXPECT_NE(e.find("m.obj:7:7"), std::string::npos) << e;  // the "99" of "f 1 2 99"
  EXPECT_NE(e.find("1 to 3"), std::string::npos) << e;
  EXPECT_NE(e.find("found 99"), std::string::npos) << e;
}

TEST(ObjCheck, EveryKindOfBadIndexIsRefused) {
  for (const char* f : {"f 0 1 2", "f 1 2 -4", "f 1 2 x", "f 1/2 2/1 3/1", "f 1//2 2//1 3//1", "f 1 2",
                        "f 1 2 99999999999999999999", "f 1/1/1/1 2 3"})
    EXPECT_NE(error_of(kTriangle + f + "\n"), "") << f;
}

TEST(ObjCheck, NonFiniteOrHugeVerticesAreRefused) {
  EXPECT_NE(error_of("v nan 0 0\n"), "");
  EXPECT_NE(error_of("v 1e300 0 0\n"), "");
  EXPECT_NE(error_of("v 0 0\n"), "");
}

TEST(ObjCheck, TheLoaderRefusesABadModelBeforeReadingIt) {
  const auto p = std::filesystem::temp_directory_path() / "pheagle_bad_model.obj";
  std::ofstream(p) << kTriangle << "f 1 2 1000000\n";
  try {
    load_aircraft_model(p.string());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":6"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pheagle
