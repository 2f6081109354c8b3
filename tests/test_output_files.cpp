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

TEST_CASE("output files: a bad target is refused at once, naming it and what it is for") {
  TempDir dir("test_output_files");
  OutputFiles files;
  CHECK_THROWS_WITH(files.add("", "the lines (-o)"), "the lines (-o): the file name is empty.");
  CHECK_THROWS_WITH(files.add(dir.path().string(), "the lines (-o)"),
                    "the lines (-o) '" + dir.path().string() + "' is a directory.");
  const std::string missing = dir.file("no/such/lines.obj");
  CHECK_THROWS_WITH(files.add(missing, "the lines (-o)"),
                    Catch::StartsWith("cannot write the lines (-o) '" + missing + "'") &&
                        Catch::Contains("does not exist"));
  CHECK_THROWS_AS(files.add(missing, "the lines (-o)"), IoError);
  // Nothing was created by the refused outputs.
  CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("output files: the temporary file is beside its target; a device is written in place") {
  TempDir dir("test_output_files");
  const std::string target = dir.file("lines.obj");
  std::ofstream(target) << "old";
  {
    OutputFiles files;
    const std::string temporary = files.add(target, "the lines");
    CHECK(temporary != target);
    CHECK(fs::path(temporary).parent_path() == fs::path(target).parent_path());
    CHECK(fs::exists(temporary));
    CHECK(fs::file_size(temporary) == 0);
    CHECK(files.add("/dev/null", "the report") == "/dev/null");
    std::ofstream(temporary) << "new";
    CHECK(read_bytes(target) == "old");  // until commit()
    files.commit();
    CHECK_FALSE(fs::exists(temporary));
  }
  CHECK(read_bytes(target) == "new");
  CHECK(fs::exists("/dev/null"));
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
}

TEST_CASE("output files: same_file sees through symbolic links") {
  TempDir dir("test_output_files");
  const std::string file = dir.file("a.obj");
  std::ofstream(file) << "a";
  fs::create_symlink(file, dir.file("link.obj"));
  CHECK(same_file(file, dir.file("link.obj")));
  CHECK(same_file(dir.file("missing.obj"), dir.file("./missing.obj")));  // both absent
  CHECK_FALSE(same_file(dir.file("missing.obj"), dir.file("other.obj")));
  OutputFiles files({file});
  CHECK_THROWS_WITH(files.add(dir.file("link.obj"), "the lines"),
                    Catch::Contains("is the input file"));
}
