// The product's acceptance criteria: clouds sampled on the surfaces of CAD shapes (never
// their mesh vertices) at about 20k points, through the whole pipeline, scored against the
// true sharp edges. Tolerance: 2 mean sample spacings. Do not loosen these thresholds to
// make a run pass: they are what the program promises.
#include "featurelines/io.h"
#include "featurelines/pipeline.h"
#include "featurelines/prune_branches.h"
#include "featurelines/tools/evaluation.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace featurelines;
using featurelines::testing::read_bytes;
using featurelines::testing::TempDir;
using namespace featurelines::tools;

namespace {

constexpr std::size_t kPoints = 20000;
constexpr std::uint64_t kSeed = 2005;

struct Case {
  std::vector<Vec3> cloud;
  std::vector<LineSegment> truth;
  double tau = 0;  ///< 2 mean spacings
};

Case sampled(const TriangleMesh& mesh, std::vector<LineSegment> truth) {
  Case c;
  c.cloud = sample_surface(mesh, kPoints, kSeed);
  c.truth = std::move(truth);
  c.tau = 2 * mean_spacing(mesh, kPoints);
  return c;
}

/// Runs the pipeline with the default parameters and checks the geometric criteria: every
/// output vertex within tau of a true edge, and >= 90% of the true length with output
/// within tau. Returns the result for the topological checks.
Result run_and_check_geometry(const std::string& name, const Case& c) {
  const Result result = extract_feature_lines(c.cloud, Parameters{});
  const double worst = max_vertex_distance(result.lines, c.truth);
  const Score score = score_lines(result.lines, c.truth, c.tau);
  INFO(name << ": " << result.lines.n_vertices() << " vertices, " << result.lines.n_edges()
            << " edges; max vertex distance " << worst / (c.tau / 2)
            << " spacings (limit 2); precision " << score.precision << ", recall "
            << score.recall << " (limit 0.9); " << score.components << " components, "
            << score.open_ends << " open ends, " << score.junctions << " junctions");
  CHECK(result.lines.n_edges() > 0);
  CHECK(worst <= c.tau);
  CHECK(score.recall >= 0.9);
  return result;
}

/// The boundary squares of the six faces of make_cube(), each closed (first point last).
std::vector<std::vector<Vec3>> cube_face_loops() {
  std::vector<std::vector<Vec3>> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-0.5f, 0.5f}) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      std::vector<Vec3> loop;
      for (const auto& [a, b] : {std::pair{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f},
                                 {-0.5f, 0.5f}, {-0.5f, -0.5f}}) {
        Vec3 corner;
        corner[axis] = side;
        corner[u] = a;
        corner[w] = b;
        loop.push_back(corner);
      }
      faces.push_back(loop);
    }
  return faces;
}

}  // namespace

TEST_CASE("end to end: cube, 12 edges as one closed network, every face loop closed") {
  const Shape cube = make_cube();
  const Case c = sampled(cube.mesh, sharp_segments(cube));
  const Result result = run_and_check_geometry("cube", c);
  const Score score = score_lines(result.lines, c.truth, c.tau);
  INFO(score.components << " components, " << score.open_ends << " open ends");
  CHECK(score.components == 1);
  CHECK(score.open_ends == 0);
  // Every face is bounded by a closed loop of the output: the corners are joined.
  CHECK(closed_loops_recovered(result.lines, cube_face_loops(), c.tau) == 6);
}

TEST_CASE("end to end: cube face loops closed on other samplings") {
  // Seeds 1 to 16: before the corner steps of step 7 (slide_junctions_to_corners,
  // remove_spikes_at_junctions) 7 of them left a face open; seed 8 also needs the repeated
  // removal of one-edge wrong endings (without it a stretch of one edge is missing).
  const Shape cube = make_cube();
  const double tau = 2 * mean_spacing(cube.mesh, kPoints);
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const Result result = extract_feature_lines(sample_surface(cube.mesh, kPoints, seed), {});
    INFO("seed " << seed);
    CHECK(closed_loops_recovered(result.lines, cube_face_loops(), tau) == 6);
  }
}

TEST_CASE("end to end: item 8 of step 7 joins ends, making no edge longer and no line farther") {
  // Two clouds where ends are left beside other lines (counted when this was written: the
  // bent tube 9 open ends without item 8, 6 with it; the noisy phone 6 and 4).
  struct Cloud {
    const char* name;
    Shape shape;
    double noise;
  };
  const std::vector<Cloud> clouds = {{"bent tube with rims", make_bent_tube_with_rims(), 0.0},
                                     {"phone, 0.2% noise", make_phone(), 0.002}};
  const auto longest_edge = [](const LineMesh& lines) {
    double longest = 0;
    for (auto e : lines.edges()) longest = std::max(longest, double(lines.calc_edge_length(e)));
    return longest;
  };
  for (const Cloud& c : clouds) {
    INFO(c.name);
    const std::vector<Vec3> cloud = sample_surface(c.shape.mesh, 4000, 7, c.noise);
    const double tau = 2 * mean_spacing(c.shape.mesh, 4000);
    Parameters without;
    without.polish.end_join_factor = 0;
    const Result a = extract_feature_lines(cloud, Parameters{});
    const Result b = extract_feature_lines(cloud, without);
    const std::vector<LineSegment> truth = sharp_segments(c.shape);
    const Score with_join = score_lines(a.lines, truth, tau);
    const Score without_join = score_lines(b.lines, truth, tau);
    INFO("open ends " << with_join.open_ends << " with item 8, " << without_join.open_ends
                      << " without");
    CHECK(with_join.open_ends < without_join.open_ends);
    // Every joining edge is at most as long as the end's own edge was.
    CHECK(longest_edge(a.lines) <= longest_edge(b.lines));
    // Nothing moved: every vertex is one of the run without item 8.
    std::set<std::array<float, 3>> before;
    for (auto v : b.lines.vertices()) {
      const auto p = b.lines.point(v);
      before.insert({p[0], p[1], p[2]});
    }
    bool moved = false;
    for (auto v : a.lines.vertices()) {
      const auto p = a.lines.point(v);
      moved = moved || before.count({p[0], p[1], p[2]}) == 0;
    }
    CHECK_FALSE(moved);
    // Step 6 ran after the joins: no branch shorter than LONG_BRANCH is left.
    FeatureGraph graph(a.lines.n_vertices());
    for (auto e : a.lines.edges()) {
      const auto h = a.lines.halfedge_handle(e, 0);
      graph.add_edge(Index(a.lines.from_vertex_handle(h).idx()),
                     Index(a.lines.to_vertex_handle(h).idx()));
    }
    CHECK(prune_short_branches(graph, Parameters{}.graph.long_branch).edge_count() ==
          graph.edge_count());
  }
}

TEST_CASE("end to end: cylinder, the two rims as two closed loops") {
  const Shape cylinder = make_cylinder();
  const Case c = sampled(cylinder.mesh, sharp_segments(cylinder));
  const Result result = run_and_check_geometry("cylinder", c);
  const Score score = score_lines(result.lines, c.truth, c.tau);
  const std::size_t loops = closed_loops_recovered(result.lines, cylinder.sharp_curves, c.tau);
  INFO(loops << " of 2 rims closed; " << score.components << " components, " << score.open_ends
             << " open ends");
  CHECK(loops == 2);
  CHECK(score.components == 2);
  CHECK(score.open_ends == 0);
}

TEST_CASE("end to end: fandisk, 90% of the sharp edges (dihedral > 30 degrees)") {
  const TriangleMesh mesh = read_triangle_mesh(FEATURELINES_DATA_DIR "/fandisk_pmp.off");
  const Case c = sampled(mesh, sharp_edges_by_dihedral(mesh, 30.0));
  const Result result = extract_feature_lines(c.cloud, Parameters{});
  const Score score = score_lines(result.lines, c.truth, c.tau);
  INFO("precision " << score.precision << ", recall " << score.recall << " (limit 0.9)");
  CHECK(score.recall >= 0.9);
}

// The fandisk mesh also has creases of 22-23 degrees: pairs of them side by side, one
// sample spacing apart, make a 45-degree turn at the sampling scale of 20k points (two
// facets of a coarse fillet near x = 0, y = -0.9). The detector finds them, as it should find
// any crease steeper than its 21-degree minimum. So the vertex-distance check runs against
// every crease > 20 degrees, and so does precision, while recall stays measured against
// the > 30 degree truth.
TEST_CASE("end to end: fandisk, every vertex on a crease > 20 degrees") {
  const TriangleMesh mesh = read_triangle_mesh(FEATURELINES_DATA_DIR "/fandisk_pmp.off");
  const Case c = sampled(mesh, sharp_edges_by_dihedral(mesh, 20.0));
  const Result result = extract_feature_lines(c.cloud, Parameters{});
  const double worst = max_vertex_distance(result.lines, c.truth);
  const Score score = score_lines(result.lines, c.truth, c.tau);
  INFO("max vertex distance " << worst / (c.tau / 2) << " spacings (limit 2); precision "
                              << score.precision << " (limit 0.95)");
  CHECK(result.lines.n_edges() > 0);
  CHECK(worst <= c.tau);
  CHECK(score.precision >= 0.95);
}

TEST_CASE("end to end: block, dihedral > 30 degrees") {
  const TriangleMesh mesh = read_triangle_mesh(FEATURELINES_DATA_DIR "/block_vhacd.off");
  run_and_check_geometry("block", sampled(mesh, sharp_edges_by_dihedral(mesh, 30.0)));
}

TEST_CASE("end to end: deterministic output, with 1 or 2 threads") {
  TempDir dir("test_e2e");
  const Shape shape = make_cylinder_with_hole();
  const auto cloud = sample_surface(shape.mesh, kPoints, kSeed);
  std::string first;
  for (int run = 0; run < 3; ++run) {
    Parameters parameters;
    parameters.threads = run == 0 ? 1 : 2;
    const Result result = extract_feature_lines(cloud, parameters);
    const std::string path = dir.file("lines" + std::to_string(run) + ".obj");
    write_lines_obj(path, result.lines);
    const std::string bytes = read_bytes(path);
    if (run == 0) {
      first = bytes;
      CHECK(!first.empty());
    } else {
      INFO("run " << run << " with " << parameters.threads << " threads");
      CHECK(bytes == first);
    }
  }
}

TEST_CASE("end to end: the program writes the library's lines") {
  TempDir dir("test_e2e");
  // The bundled sample, regenerated here, is what the program reads.
  const std::string input = FEATURELINES_SAMPLES_DIR "/cube.ply";
  const PointCloud cloud = read_point_cloud(input);
  REQUIRE(cloud.points == sample_surface(make_cube().mesh, kPoints, kSeed));
  const Result result = extract_feature_lines(cloud.points, Parameters{});
  write_lines_obj(dir.file("library.obj"), result.lines);

  const std::string command = std::string("'") + FEATURELINES_PROGRAM + "' '" + input +
                              "' -o '" + dir.file("program.obj") + "' --report > '" +
                              dir.file("stdout.txt") + "' 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(read_bytes(dir.file("program.obj")) == read_bytes(dir.file("library.obj")));
  const std::string out = read_bytes(dir.file("stdout.txt"));
  CHECK_THAT(out, Catch::Contains("Table 1") && Catch::Contains("Table 2") &&
                      Catch::Contains("G_clean"));
}
