// The program's outputs (issues 9 and 13): the format from the extension, standard output,
// --report-json, and output safety: an output is never an input or another output, a
// failure leaves no output behind, a failed write to standard output is an error.
#include <catch2/catch.hpp>

#include "test_support.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;
using featurelines::testing::read_bytes;
using featurelines::testing::TempDir;

namespace {

using Run = featurelines::testing::ProgramRun;
using featurelines::testing::run_program;

/// The names in the folder, but the input.
std::set<std::string> outputs_in(const TempDir& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    if (entry.path().filename() != "cube.ply") names.insert(entry.path().filename().string());
  return names;
}

const std::string kCube = "'" FEATURELINES_SAMPLES_DIR "/cube.ply'";

/// The integer value of "key": N in a JSON text (the first one), or -1.
long long json_integer(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9]+)"))) return -1;
  return std::stoll(m[1]);
}

}  // namespace

TEST_CASE("outputs: the format follows the extension; - is standard output") {
  TempDir dir("test_outputs");
  const Run obj = run_program(dir, kCube + " -o lines.obj");
  REQUIRE(obj.exit_code == 0);
  const std::string text = read_bytes(dir.file("lines.obj"));
  CHECK(text.rfind("v ", 0) == 0);
  // One l record per polyline: far fewer records than edges.
  std::size_t l_records = 0;
  for (std::size_t at = text.find("\nl "); at != std::string::npos; at = text.find("\nl ", at + 1))
    ++l_records;
  CHECK(l_records > 0);
  CHECK(l_records < 60);

  REQUIRE(run_program(dir, kCube + " -o lines.ply").exit_code == 0);
  CHECK(read_bytes(dir.file("lines.ply")).find("element edge ") != std::string::npos);
  REQUIRE(run_program(dir, kCube + " -o lines.dxf").exit_code == 0);
  CHECK(read_bytes(dir.file("lines.dxf")).find("POLYLINE") != std::string::npos);

  const Run stl = run_program(dir, kCube + " -o lines.stl");
  CHECK(stl.exit_code == 1);
  CHECK_THAT(stl.err, Catch::Contains("unknown file type") && Catch::Contains(".obj, .ply or .dxf"));
  CHECK_FALSE(fs::exists(dir.file("lines.stl")));

  const Run to_stdout = run_program(dir, kCube + " -o -");
  REQUIRE(to_stdout.exit_code == 0);
  CHECK(to_stdout.out == text);  // the same bytes; the summary went to stderr
  CHECK_THAT(to_stdout.err, Catch::Contains("line edges"));
  const Run ply_stdout = run_program(dir, kCube + " -o - --output-format ply");
  REQUIRE(ply_stdout.exit_code == 0);
  CHECK(ply_stdout.out == read_bytes(dir.file("lines.ply")));
  CHECK(outputs_in(dir) == std::set<std::string>{"lines.obj", "lines.ply", "lines.dxf"});
}

TEST_CASE("outputs: --report-json has the tables, the parameters used and the counts") {
  TempDir dir("test_outputs");
  const Run r = run_program(dir, kCube + " --report-json report.json -o lines.obj");
  REQUIRE(r.exit_code == 0);
  const std::string json = read_bytes(dir.file("report.json"));
  CHECK_THAT(json, Catch::StartsWith("{\n") && Catch::EndsWith("}\n") &&
                       Catch::Contains("\"program\": \"featurelines\"") &&
                       Catch::Contains("\"version\": \"0.1.0\"") &&
                       Catch::Contains("\"table1\"") && Catch::Contains("\"table2\"") &&
                       Catch::Contains("\"G_pruned_mst\"") &&
                       Catch::Contains("\"segmentation.normals\": \"auto\"") &&
                       Catch::Contains("\"normals\": \"1-ring PCA\""));
  // The summary line on stdout and the JSON agree.
  std::smatch m;
  REQUIRE(std::regex_search(r.out, m, std::regex("([0-9]+) line vertices, ([0-9]+) line edges")));
  CHECK(json_integer(json, "line_vertices") == std::stoll(m[1]));
  CHECK(json_integer(json, "line_edges") == std::stoll(m[2]));
  CHECK(json_integer(json, "points") == 20000);
  // The automatic choices are reported, not the 0 that asked for them.
  CHECK(json_integer(json, "graph.large_segment_size") == 0);  // as given ...
  const std::string chosen = json.substr(json.find("\"chosen\""));
  CHECK(json_integer(chosen, "large_segment_size") > 1);  // ... and as used
  CHECK(json_integer(json, "face_loops") >= 6);
  CHECK(json_integer(json, "open_ends") >= 0);
  CHECK(json_integer(json, "outliers") == 0);  // a clean sample has none
  // Balanced braces: one object.
  CHECK(std::count(json.begin(), json.end(), '{') == std::count(json.begin(), json.end(), '}'));
}

TEST_CASE("outputs: never an input, never two outputs in one file") {
  TempDir dir("test_outputs");
  fs::copy_file(FEATURELINES_SAMPLES_DIR "/cube.ply", dir.file("cube.ply"));
  const std::string original = read_bytes(dir.file("cube.ply"));
  fs::create_hard_link(dir.file("cube.ply"), dir.file("hard.ply"));
  fs::create_symlink(dir.file("cube.ply"), dir.file("link.obj"));
  for (const std::string& arguments :
       {std::string("cube.ply -o cube.ply"), std::string("cube.ply -o ./cube.ply"),
        std::string("cube.ply -o link.obj"), std::string("cube.ply --segments-ply hard.ply"),
        std::string("cube.ply --report-json cube.ply")}) {
    INFO(arguments);
    const Run r = run_program(dir, arguments);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("featurelines: error: ") && Catch::Contains("input"));
    CHECK(read_bytes(dir.file("cube.ply")) == original);
  }
  const Run same = run_program(dir, "cube.ply -o a.ply --segments-ply a.ply");
  CHECK(same.exit_code == 1);
  CHECK_THAT(same.err, Catch::Contains("same file"));
  const Run two_stdout = run_program(dir, "cube.ply -o - --report-json -");
  CHECK(two_stdout.exit_code == 1);
  CHECK(outputs_in(dir) == std::set<std::string>{"hard.ply", "link.obj"});
}

TEST_CASE("outputs: a failure leaves no output behind") {
  TempDir dir("test_outputs");
  SECTION("a failed --segments-ply (a full device, a missing folder)") {
    for (const char* segments : {"/dev/full", "nofolder/s.ply"}) {
      INFO(segments);
      const Run r = run_program(dir, kCube + " -o lines.obj --report-json r.json --segments-ply " + segments);
      CHECK(r.exit_code == 1);
      CHECK_THAT(r.err, Catch::Contains("featurelines: error: "));
      CHECK(outputs_in(dir).empty());
    }
  }
  SECTION("an error in the input") {
    std::ofstream(dir.file("bad.xyz")) << "0 0 0\n1 1\n";
    const Run r = run_program(dir, "bad.xyz -o lines.obj --segments-ply s.ply");
    CHECK(r.exit_code == 1);
    CHECK(outputs_in(dir) == std::set<std::string>{"bad.xyz"});
  }
  SECTION("an existing output is kept as it was when the run fails") {
    std::ofstream(dir.file("lines.obj")) << "old";
    const Run r = run_program(dir, kCube + " -o lines.obj --segments-ply /dev/full");
    CHECK(r.exit_code == 1);
    CHECK(read_bytes(dir.file("lines.obj")) == "old");
    CHECK(outputs_in(dir) == std::set<std::string>{"lines.obj"});
  }
}

TEST_CASE("outputs: a failed write to standard output is an error") {
  TempDir dir("test_outputs");
  for (const std::string& arguments : {kCube + " --report -o lines.obj", kCube + " -o -",
                                       kCube + " --report-json -"}) {
    INFO(arguments);
    const Run r = run_program(dir, arguments, 120, "> /dev/full");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("standard output"));
    CHECK(outputs_in(dir).empty());  // and lines.obj was not left either
  }
}
