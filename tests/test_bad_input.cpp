// Bad and degenerate input, through the library and through the program: a clear message,
// a clean failure or an empty result, never a crash or a hang.
#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/pipeline.h"
#include "featurelines/version.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace featurelines;
using featurelines::testing::read_bytes;
using featurelines::testing::TempDir;

namespace {

/// Seeded points uniform in the unit square of the plane z = 0.2 x + 0.1 y (tilted, so no
/// coordinate is constant).
std::vector<Vec3> plane_points(std::size_t n) {
  std::vector<Vec3> points;
  std::uint64_t state = 12345;
  auto next = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<float>((state >> 40) * 0x1.0p-24);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const float x = next(), y = next();
    points.emplace_back(x, y, 0.2f * x + 0.1f * y);
  }
  return points;
}

std::vector<Vec3> line_points(std::size_t n) {
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < n; ++i) {
    const float t = float(i) / float(n);
    points.emplace_back(t, 2 * t, -t);
  }
  return points;
}

void write_xyz(const std::string& path, const std::vector<Vec3>& points) {
  std::ofstream out(path);
  out.precision(9);
  for (const Vec3& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
}

/// The library's message for bad input, or "" if it did not throw InvalidInput.
std::string invalid_input_message(const std::vector<Vec3>& points,
                                  const Parameters& parameters = Parameters{},
                                  const std::vector<Vec3>* normals = nullptr) {
  try {
    extract_feature_lines(points, parameters, {}, normals);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

// run_program (test_support.h): a crash or a hang shows as an exit code other than 0, 1
// and 2 (timeout's 124, or 128 + the signal).
using Run = featurelines::testing::ProgramRun;
using featurelines::testing::run_program;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The last line of the program's stderr: its error message comes after the progress lines.
std::string last_line(const std::string& text) {
  const auto lines = lines_of(text);
  return lines.empty() ? std::string() : lines.back();
}

}  // namespace

TEST_CASE("bad input: the library refuses unusable clouds with a clear message") {
  SECTION("empty") {
    CHECK_THAT(invalid_input_message({}), !Catch::Equals(""));
  }
  SECTION("fewer points than k + 1") {
    Parameters p;
    p.segmentation.k = 15;
    const auto points = plane_points(10);
    CHECK_THAT(invalid_input_message(points, p), !Catch::Equals(""));
    CHECK_THAT(invalid_input_message(plane_points(15), p), !Catch::Equals(""));
  }
  SECTION("non-finite coordinates") {
    auto points = plane_points(500);
    points[123][1] = std::numeric_limits<float>::quiet_NaN();
    CHECK_THAT(invalid_input_message(points), !Catch::Equals(""));
    points[123][1] = std::numeric_limits<float>::infinity();
    CHECK_THAT(invalid_input_message(points), !Catch::Equals(""));
  }
  SECTION("parameters out of range") {
    const auto points = plane_points(500);
    Parameters p;
    p.segmentation.k = 2;
    CHECK_THAT(invalid_input_message(points, p), !Catch::Equals(""));
    p = Parameters{};
    p.segmentation.alpha_degrees = -1;
    CHECK_THAT(invalid_input_message(points, p), !Catch::Equals(""));
    p = Parameters{};
    p.graph.long_branch = 0;
    CHECK_THAT(invalid_input_message(points, p), !Catch::Equals(""));
  }
  SECTION("input normals asked for but missing or of the wrong count") {
    const auto points = plane_points(500);
    Parameters p;
    p.segmentation.normals = NormalEstimation::input;
    CHECK_THAT(invalid_input_message(points, p), !Catch::Equals(""));
    const std::vector<Vec3> too_few(10, Vec3(0, 0, 1));
    CHECK_THAT(invalid_input_message(points, p, &too_few), !Catch::Equals(""));
  }
}

TEST_CASE("bad input: degenerate clouds give no lines or a clear refusal, never a crash") {
  SECTION("all points on one plane: valid, no feature lines") {
    const Result result = extract_feature_lines(plane_points(5000), Parameters{});
    CHECK(result.lines.n_edges() == 0);
    CHECK(result.segment_of_point.size() == 5000);
  }
  SECTION("all points on a line: refused or no lines") {
    try {
      const Result result = extract_feature_lines(line_points(2000), Parameters{});
      CHECK(result.lines.n_edges() == 0);
    } catch (const InvalidInput& e) {
      CHECK(std::string(e.what()).size() > 10);
    }
  }
  SECTION("all points at one place: refused or no lines") {
    try {
      const Result result =
          extract_feature_lines(std::vector<Vec3>(100, Vec3(1, 2, 3)), Parameters{});
      CHECK(result.lines.n_edges() == 0);
    } catch (const InvalidInput& e) {
      CHECK(std::string(e.what()).size() > 10);
    }
  }
  SECTION("every point twice: the cube's lines are still found") {
    const auto cube = tools::make_cube();
    auto points = tools::sample_surface(cube.mesh, 10000, 7);
    const std::size_t n = points.size();
    for (std::size_t i = 0; i < n; ++i) points.push_back(points[i]);
    const Result result = extract_feature_lines(points, Parameters{});
    CHECK(result.lines.n_edges() > 0);
    CHECK(result.segment_of_point.size() == 2 * n);
    for (auto v : result.lines.vertices())
      for (int d = 0; d < 3; ++d) REQUIRE(std::isfinite(result.lines.point(v)[d]));
  }
}

TEST_CASE("bad input: the program prints the message and exits non-zero") {
  TempDir dir("test_bad");
  const std::string out = "-o '" + dir.file("lines.obj") + "'";

  SECTION("missing file") {
    const Run r = run_program(dir, "'" + dir.file("nothing.ply") + "' " + out);
    CHECK(r.exit_code == 1);
    CHECK_THAT(last_line(r.err), Catch::StartsWith("featurelines: error: ") && Catch::Contains("nothing.ply"));
  }
  SECTION("malformed file") {
    std::ofstream(dir.file("bad.xyz")) << "0 0 0\n1 1\n";
    const Run r = run_program(dir, "'" + dir.file("bad.xyz") + "' " + out);
    CHECK(r.exit_code == 1);
    CHECK_THAT(last_line(r.err), Catch::StartsWith("featurelines: error: ") && Catch::Contains("line 2"));
  }
  SECTION("unknown file type") {
    std::ofstream(dir.file("cloud.stl")) << "solid\n";
    const Run r = run_program(dir, "'" + dir.file("cloud.stl") + "' " + out);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("unknown file type"));
  }
  SECTION("empty cloud") {
    std::ofstream(dir.file("empty.xyz")) << "# no points\n";
    const Run r = run_program(dir, "'" + dir.file("empty.xyz") + "' " + out);
    CHECK(r.exit_code == 1);
    CHECK_THAT(last_line(r.err), Catch::StartsWith("featurelines: error: "));
  }
  SECTION("fewer points than k") {
    write_xyz(dir.file("few.xyz"), plane_points(8));
    const Run r = run_program(dir, "'" + dir.file("few.xyz") + "' " + out + " --k 10");
    CHECK(r.exit_code == 1);
    CHECK_THAT(last_line(r.err), Catch::StartsWith("featurelines: error: "));
  }
  SECTION("NaN coordinates") {
    std::ofstream xyz(dir.file("nan.xyz"));
    for (const Vec3& p : plane_points(200)) xyz << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    xyz << "nan 0 0\n";
    xyz.close();
    const Run r = run_program(dir, "'" + dir.file("nan.xyz") + "' " + out);
    CHECK(r.exit_code == 1);
    CHECK_THAT(last_line(r.err), Catch::StartsWith("featurelines: error: "));
  }
  SECTION("normals asked for, none in the file") {
    write_xyz(dir.file("plain.xyz"), plane_points(200));
    const Run r = run_program(dir, "'" + dir.file("plain.xyz") + "' " + out + " --normals input");
    CHECK(r.exit_code == 1);
    CHECK_THAT(last_line(r.err), Catch::StartsWith("featurelines: error: "));
  }
  SECTION("a plane is not an error: an OBJ without lines") {
    write_xyz(dir.file("plane.xyz"), plane_points(3000));
    const Run r = run_program(dir, "'" + dir.file("plane.xyz") + "' " + out);
    CHECK(r.exit_code == 0);
    // stderr is not a terminal here: one progress line per step, and nothing else.
    for (const std::string& line : lines_of(r.err)) CHECK_THAT(line, Catch::StartsWith("featurelines: ["));
    CHECK(fs::exists(dir.file("lines.obj")));
    CHECK(read_bytes(dir.file("lines.obj")).find("\nl ") == std::string::npos);
  }
  SECTION("an output that cannot be written") {
    write_xyz(dir.file("plane.xyz"), plane_points(3000));
    const Run r = run_program(dir, "'" + dir.file("plane.xyz") + "' -o '" +
                                       dir.file("no/such/dir/lines.obj") + "'");
    CHECK(r.exit_code == 1);
    CHECK_THAT(last_line(r.err), Catch::StartsWith("featurelines: error: ") && Catch::Contains("lines.obj"));
  }
}

TEST_CASE("bad input: a bad flag exits 2 with one line that names it") {
  TempDir dir("test_bad");
  const std::string input = "'" FEATURELINES_SAMPLES_DIR "/cube.ply'";
  const std::string out = " -o '" + dir.file("x.obj") + "'";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {input + " --no-such-flag", "--no-such-flag"},
      {input + " --k", "--k needs a value"},
      {input + " --k abc", "--k"},
      {input + " --k 5x", "--k"},
      {input + " --alpha 1e999", "--alpha"},
      {input + " --normals sideways", "--normals"},
      {input + " --threads -1", "--threads"},
      {input + " --seed -3", "--seed"},
      {input, "nothing to do"},
      {std::string("-o x.obj"), "no input file"},
      {input + " other.ply -o x.obj", "more than one input"},
      {input + " --report=yes", "--report takes no value"},
      // Issue 9: out-of-range values are refused, naming the flag, and a huge integer does
      // not wrap around.
      {input + out + " --min-crease-angle 400", "--min-crease-angle must be in [0, 90], got 400"},
      {input + out + " --noise-threshold -1", "--noise-threshold must be in [0, 10], got -1"},
      {input + out + " --max-new-edge-factor 1e308", "--max-new-edge-factor must be in"},
      {input + out + " --gap-closing-factor 1e308", "--gap-closing-factor must be in"},
      {input + out + " --k 2147483647", "--k must be an integer in [4, 1000], got 2147483647"},
      {input + out + " --k 99999999999999999999", "--k must be an integer in"},
      {input + out + " --long-branch 180", "--long-branch must be an integer in [1, 50]"},
      {input + out + " --large-neighbor-depth 1000", "--large-neighbor-depth"},
      {input + out + " --alpha 0", "--alpha must be in (0, 90], got 0"},
      {input + out + " --polish=maybe", "--polish expects true or false"},
      {input + out + " --no-polish=1", "--no-polish takes no value"},
      {input + out + " --no-k", "unknown option '--no-k'"},
  };
  for (const auto& [arguments, message] : cases) {
    INFO(arguments);
    const Run r = run_program(dir, arguments);
    CHECK(r.exit_code == 2);
    CHECK(lines_of(r.err).size() == 1);
    CHECK_THAT(r.err, Catch::StartsWith("featurelines: ") && Catch::Contains(message) &&
                          Catch::Contains("see featurelines --help"));
    CHECK_FALSE(fs::exists(dir.file("x.obj")));
  }
  const Run help = run_program(dir, "--help");
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("usage:") && Catch::Contains("--large-segment-size") &&
                           Catch::Contains("--max-new-edge-factor"));
}

TEST_CASE("bad input: --version, --quiet and --verbose") {
  TempDir dir("test_bad");
  const std::string input = "'" FEATURELINES_SAMPLES_DIR "/cube.ply'";
  const std::string out = " -o '" + dir.file("x.obj") + "'";
  const Run version = run_program(dir, "--version");
  CHECK(version.exit_code == 0);
  CHECK(version.out == "featurelines " FEATURELINES_VERSION_STRING "\n");
  const Run quiet = run_program(dir, input + out + " --quiet");
  CHECK(quiet.exit_code == 0);
  CHECK(quiet.out.empty());
  CHECK(quiet.err.empty());
  const Run normal = run_program(dir, input + out);
  CHECK(normal.exit_code == 0);
  CHECK_THAT(normal.out, Catch::Contains("line vertices"));
  // Not a terminal: one line per step, the last one at 100 %.
  CHECK_THAT(last_line(normal.err), Catch::Equals("featurelines: [100%] done"));
  const Run verbose = run_program(dir, input + out + " --verbose --no-polish");
  CHECK(verbose.exit_code == 0);
  CHECK_THAT(verbose.err, Catch::Contains("polish=false") && Catch::Contains("k=15") &&
                              Catch::Contains("Table 1") && Catch::Contains("Table 2"));
}
