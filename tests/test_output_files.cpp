// Outputs that appear all together or not at all (output_files.h): never an input, never two
// outputs in one file, nothing left behind without commit().
#include "featurelines/errors.h"
#include "featurelines/output_files.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;
using namespace featurelines;
using featurelines::testing::read_bytes;
using featurelines::testing::TempDir;

TEST_CASE("output files: all or none, never an input, never twice the same file") {
  TempDir dir("test_output_files");
  const std::string input = dir.file("cloud.ply");
  std::ofstream(input) << "input";
  SECTION("an output equal to the input, by name, by path or by hard link, is refused") {
    fs::create_hard_link(input, dir.file("hard.ply"));
    fs::create_directory(dir.file("sub"));
    for (const std::string& target :
         {input, dir.file("sub/../cloud.ply"), dir.file("hard.ply")}) {
      INFO(target);
      OutputFiles files({input});
      CHECK_THROWS_WITH(files.add(target, "the lines"), Catch::Contains("input"));
    }
    CHECK(read_bytes(input) == "input");
  }
  SECTION("two outputs to one file are refused") {
    OutputFiles files({input});
    files.add(dir.file("a.obj"), "the lines");
    CHECK_THROWS_WITH(files.add(dir.file("./a.obj"), "the segments"),
                      Catch::Contains("same file"));
  }
  SECTION("without commit nothing is left; with commit, every output") {
    {
      OutputFiles files({input});
      std::ofstream(files.add(dir.file("a.obj"), "a")) << "a";
      std::ofstream(files.add(dir.file("b.ply"), "b")) << "b";
    }
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
    OutputFiles files({input});
    std::ofstream(files.add(dir.file("a.obj"), "a")) << "a";
    std::ofstream(files.add(dir.file("b.ply"), "b")) << "b";
    CHECK_FALSE(fs::exists(dir.file("a.obj")));
    files.commit();
    CHECK(read_bytes(dir.file("a.obj")) == "a");
    CHECK(read_bytes(dir.file("b.ply")) == "b");
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 3);
  }
  CHECK(same_file(input, dir.file("./cloud.ply")));
  CHECK_FALSE(same_file(input, dir.file("other.ply")));
}
