// Regression of the bad-input reproducers in ../shared/reliability (see its README): every
// file goes through the program as a user would run it. It must exit 0 or 1 (never a
// signal), finish (a `timeout` guards each run, the ctest TIMEOUT the whole test), print on
// failure exactly one "featurelines: error: ..." line naming the file, and never succeed
// with a wrong result: the files the readers once misread must fail, or read the right
// number of points with the right values.
//
// The reproducers about the pipeline (degenerate geometry) and the outputs are in the
// hidden test case "[.pipeline]": ctest lists it as disabled until the branches that fix
// them are merged (cmake -DFEATURELINES_RELIABILITY_ALL=ON enables it).
#include "featurelines/io.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using featurelines::testing::read_bytes;
using featurelines::testing::TempDir;

namespace {

const std::string kDir = FEATURELINES_RELIABILITY_DIR;

using Run = featurelines::testing::ProgramRun;

Run run_without_progress(const TempDir& dir, const std::string& arguments) {
  Run run = featurelines::testing::run_program(dir, arguments, 30);
  // Off a terminal the progress goes to stderr one line per step; only the rest counts here.
  std::istringstream err(run.err);
  run.err.clear();
  for (std::string line; std::getline(err, line);)
    if (line.rfind("featurelines: [", 0) != 0) run.err += line + "\n";
  return run;
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

/// What every run must satisfy: exit 0 or 1; on 1, one error line naming `name`; on 0,
/// nothing on stderr.
void check_clean(const Run& r, const std::string& name) {
  INFO("exit " << r.exit_code << ", stderr: " << r.err.substr(0, 500));
  REQUIRE((r.exit_code == 0 || r.exit_code == 1));
  if (r.exit_code == 1) {
    CHECK_THAT(r.err, Catch::StartsWith("featurelines: error: ") && Catch::Contains(name) &&
                          Catch::EndsWith("\n"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  } else {
    CHECK(r.err.empty());
  }
}

enum class Outcome { kError, kPoints };
struct Expected {
  Outcome outcome;
  std::string detail;  // kError: a part of the message; kPoints: the point count
};

// The reader reproducers: what a correct reader does with each.
const std::map<std::string, Expected>& reader_cases() {
  static const std::map<std::string, Expected> cases = {
      {"README.md", {Outcome::kError, "unknown file type"}},
      {"gen_degen.py", {Outcome::kError, "unknown file type"}},
      {"diskfull_partial_lines.obj.sample", {Outcome::kError, "unknown file type"}},
      {"property_before_element.ply", {Outcome::kError, "before any 'element'"}},
      {"property_before_element_le.ply", {Outcome::kError, "before any 'element'"}},
      {"fuzz_ply_crash_976c92.ply", {Outcome::kError, "fuzz_ply_crash_976c92.ply"}},
      {"obj_face_no_vertices.obj", {Outcome::kError, "empty"}},
      {"obj_vertex_index_oob.obj", {Outcome::kError, "3 points"}},
      {"fuzz_obj_hbo_0009d3.obj", {Outcome::kError, "expected a number"}},
      {"fuzz_obj_assert_114f15.obj", {Outcome::kError, "expected a number"}},
      {"no_end_header.ply", {Outcome::kError, "no 'end_header'"}},
      {"truncated_in_header.ply", {Outcome::kError, "line 3"}},
      {"fuzz_ply_typo_keyword_hang.ply", {Outcome::kError, "unknown header keyword 'oprperty'"}},
      {"count_1e12_ascii.ply", {Outcome::kError, "1000000000000 vertices"}},
      {"count_1e12_be.ply", {Outcome::kError, "1000000000000 vertices"}},
      {"count_2p63_le.ply", {Outcome::kError, "9223372036854775808 vertices"}},
      {"count_word_le.ply", {Outcome::kError, "'abc', not a non-negative integer"}},
      {"count_neg_le.ply", {Outcome::kError, "'-1', not a non-negative integer"}},
      {"off_face_huge_valence.off", {Outcome::kPoints, "40"}},
      {"off_neg_faces.off", {Outcome::kError, "face count '-3'"}},
      {"off_header_only.off", {Outcome::kError, "counts"}},
      {"nan_token_ascii.ply", {Outcome::kError, "'nan' is not a finite number"}},
      {"garbage_token_ascii.ply", {Outcome::kError, "found '1,5'"}},
      {"nan_token.off", {Outcome::kError, "'nan' is not a finite number"}},
      {"nan_token.obj", {Outcome::kError, "'nan' is not a finite number"}},
      {"count_plus_one_ascii.ply", {Outcome::kError, "40 of the 41 vertices"}},
      {"count_plus_one.off", {Outcome::kError, "40 of the 41 vertices"}},
      {"missing_z_le.ply", {Outcome::kError, "no property 'z'"}},
      {"dup_x_le.ply", {Outcome::kError, "'x' appears twice"}},
      {"unknown_type_le.ply", {Outcome::kError, "'float128'"}},
      {"list_in_vertex_ascii.ply", {Outcome::kPoints, "40"}},
      {"cube40.ply", {Outcome::kPoints, "40"}},
      {"pts17.ply", {Outcome::kPoints, "17"}},
  };
  return cases;
}

// The pipeline and output reproducers (fixed on other branches): checked for a clean exit
// in the enabled test, for their correct outcome in the hidden one.
const std::set<std::string>& pipeline_files() {
  static const std::set<std::string> files = {"collinear.ply", "cube_scale_1.ply",
                                              "cube_scale_1e30.ply", "two_clusters_1e6.ply",
                                              "pts16.ply"};
  return files;
}

/// The first three numbers of each body line of an ASCII PLY: the coordinates a correct
/// reader must return, parsed independently of it.
std::vector<featurelines::Vec3> ascii_ply_coordinates(const std::string& path) {
  std::istringstream in(read_bytes(path));
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
  }
  std::vector<featurelines::Vec3> points;
  float x, y, z;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    if (fields >> x >> y >> z) points.emplace_back(x, y, z);
  }
  return points;
}

}  // namespace

TEST_CASE("reliability: every reproducer exits cleanly, the reader ones as they should") {
  REQUIRE(fs::is_directory(kDir));
  TempDir dir("test_reliability");
  const std::string out = "-o " + quoted(dir.file("lines.obj"));
  SECTION("every file of the folder") {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kDir)) {
    const std::string name = entry.path().filename().string();
    const std::string path = entry.path().string();
    INFO(name);
    const auto expected = reader_cases().find(name);
    const bool pipeline = pipeline_files().count(name) > 0;
    // A new reproducer must be given its expected outcome here.
    CHECK((expected != reader_cases().end() || pipeline));
    ++files;
    const Run r = run_without_progress(dir, quoted(path) + " " + out);
    check_clean(r, name);
    if (expected == reader_cases().end()) continue;
    if (expected->second.outcome == Outcome::kError) {
      CHECK(r.exit_code == 1);
      CHECK_THAT(r.err, Catch::Contains(expected->second.detail));
    } else {
      // The right count in what the program says it read, and in the library's cloud.
      CHECK_THAT(r.out, Catch::Contains(": " + expected->second.detail + " vertices"));
      CHECK(featurelines::read_point_cloud(path).points.size() ==
            std::stoul(expected->second.detail));
    }
  }
  CHECK(files >= reader_cases().size());
  }

  SECTION("the list property is skipped, not read as coordinates") {
    const std::string path = kDir + "/list_in_vertex_ascii.ply";
    const auto cloud = featurelines::read_point_cloud(path);
    const auto truth = ascii_ply_coordinates(path);
    REQUIRE(cloud.points.size() == truth.size());
    for (std::size_t i = 0; i < truth.size(); ++i)
      for (int d = 0; d < 3; ++d) REQUIRE(cloud.points[i][d] == truth[i][d]);
  }
  SECTION("a FIFO, /dev/zero and a directory are refused at once") {
    REQUIRE(::mkfifo(dir.file("fifo.ply").c_str(), 0600) == 0);
    fs::create_symlink("/dev/zero", dir.file("zero.ply"));
    fs::create_symlink("/dev/zero", dir.file("zero.xyz"));
    fs::create_directories(dir.file("folder.ply"));
    for (const char* name : {"fifo.ply", "zero.ply", "zero.xyz", "folder.ply"}) {
      INFO(name);
      const Run r = run_without_progress(dir, quoted(dir.file(name)) + " " + out);
      check_clean(r, name);
      CHECK(r.exit_code == 1);
    }
  }
}

// Hidden ("[.]"): the outcomes the degenerate and package branches promise. ctest has it
// as a disabled test until FEATURELINES_RELIABILITY_ALL=ON.
TEST_CASE("reliability: pipeline and output reproducers have their correct outcome",
          "[.pipeline]") {
  REQUIRE(fs::is_directory(kDir));
  TempDir dir("test_reliability");
  const std::string out = "-o " + quoted(dir.file("lines.obj"));
  auto run_file = [&](const std::string& name, const std::string& more = "") {
    const Run r = run_without_progress(dir, quoted(kDir + "/" + name) + " " + out + more);
    check_clean(r, name);
    return r;
  };
  auto line_vertices = [](const Run& r) {
    const auto at = r.out.find(" line vertices");
    if (at == std::string::npos) return -1L;
    const auto start = r.out.rfind(' ', at - 1);
    return std::stol(r.out.substr(start + 1, at - start - 1));
  };
  SECTION("collinear points are refused") {
    CHECK(run_file("collinear.ply").exit_code == 1);
  }
  SECTION("a cube gives lines at any scale") {
    const Run one = run_file("cube_scale_1.ply");
    const Run far = run_file("cube_scale_1e30.ply");
    CHECK(line_vertices(one) > 0);
    CHECK(line_vertices(far) > 0);
  }
  SECTION("two clusters far apart are not collinear") {
    CHECK(run_file("two_clusters_1e6.ply").exit_code == 0);
  }
  SECTION("16 points with k = 15 is enough, or the message says 16") {
    const Run r = run_file("pts16.ply");
    if (r.exit_code == 1) CHECK_THAT(r.err, !Catch::Contains("31"));
  }
  SECTION("100,000 identical points and 20 others finish") {
    std::ofstream ply(dir.file("identical.ply"), std::ios::binary);
    ply << "ply\nformat binary_little_endian 1.0\nelement vertex 100020\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n";
    featurelines::testing::Random random(5);
    for (int i = 0; i < 100020; ++i) {
      float p[3] = {0.3f, 0.3f, 0.3f};
      if (i < 20)
        for (float& c : p) c = static_cast<float>(random.uniform());
      ply.write(reinterpret_cast<const char*>(p), sizeof p);
    }
    ply.close();
    check_clean(run_without_progress(dir, quoted(dir.file("identical.ply")) + " " + out), "identical.ply");
  }
  SECTION("--long-branch 180 is refused by name; the largest allowed value finishes") {
    const Run refused =
        run_without_progress(dir, quoted(kDir + "/cube_scale_1.ply") + " " + out + " --long-branch 180");
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Catch::Contains("--long-branch") && Catch::Contains("180"));
    check_clean(run_file("cube_scale_1.ply", " --long-branch 50"), "cube_scale_1.ply");
  }
  SECTION("the output may not overwrite the input, nor another output") {
    fs::copy_file(kDir + "/cube40.ply", dir.file("in.ply"));
    const std::string before = read_bytes(dir.file("in.ply"));
    const Run same = run_without_progress(dir, quoted(dir.file("in.ply")) + " -o " + quoted(dir.file("in.ply")));
    CHECK(same.exit_code == 1);
    CHECK(read_bytes(dir.file("in.ply")) == before);
    const Run twice = run_without_progress(dir, quoted(dir.file("in.ply")) + " -o " + quoted(dir.file("a.out")) +
                                           " --segments-ply " + quoted(dir.file("a.out")));
    CHECK(twice.exit_code == 1);
  }
  SECTION("a failed second output leaves no first output behind") {
    const std::string in = quoted(kDir + "/cube_scale_1.ply");
    for (const std::string& bad : {std::string("/dev/full"), dir.file("nofolder/s.ply")}) {
      INFO(bad);
      fs::remove(dir.file("lines.obj"));
      const Run r = run_without_progress(dir, in + " " + out + " --segments-ply " + quoted(bad));
      CHECK(r.exit_code == 1);
      CHECK(!fs::exists(dir.file("lines.obj")));
    }
  }
  SECTION("a stdout write error is an error") {
    const std::string command = "timeout 30 '" + std::string(FEATURELINES_PROGRAM) + "' " +
                                quoted(kDir + "/cube_scale_1.ply") + " " + out +
                                " --report > /dev/full 2>/dev/null";
    const int status = std::system(command.c_str());
    CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 1));
  }
}
