// Degenerate geometry: duplicates, lines, coincident points, thin slabs, lattices, far
// apart patches, extreme scales and offsets, extreme LONG_BRANCH. Each gives a clear
// message or its lines, the same at any scale. None of these tests times anything: the
// inputs are large enough that a search quadratic in the duplicates or exponential in the
// branch depth would take minutes, and ctest's TIMEOUT (tests/CMakeLists.txt) fails them.
#include "featurelines/errors.h"
#include "featurelines/pipeline.h"
#include "featurelines/prune_branches.h"
#include "featurelines/segmentation.h"
#include "featurelines/tools/evaluation.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include "graph_fixtures.h"
#include "test_support.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace featurelines;
using featurelines::testing::Random;
using featurelines::tools::LineSegment;

namespace {

/// The library's message for bad input, or "" if it did not throw InvalidInput.
std::string invalid_input_message(const std::vector<Vec3>& points,
                                  const Parameters& parameters = Parameters{}) {
  try {
    extract_feature_lines(points, parameters);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

std::vector<Vec3> cube_points(std::size_t n, std::uint64_t seed = 7) {
  return tools::sample_surface(tools::make_cube().mesh, n, seed);
}

std::vector<Vec3> transformed(std::vector<Vec3> points, double scale, double offset) {
  for (Vec3& p : points)
    for (int d = 0; d < 3; ++d) p[d] = float(double(p[d]) * scale + offset);
  return points;
}

/// The points rounded to multiples of `step` (a power of two): then shifting them by a
/// multiple of it of a magnitude the float grid there still resolves is exact.
std::vector<Vec3> rounded(std::vector<Vec3> points, double step) {
  for (Vec3& p : points)
    for (int d = 0; d < 3; ++d) p[d] = float(std::round(double(p[d]) / step) * step);
  return points;
}

/// k nearest by brute force: the k smallest (squared distance, index), the point left out.
std::vector<std::vector<Index>> brute_force_neighbors(const std::vector<Vec3>& points,
                                                      std::size_t k) {
  std::vector<std::vector<Index>> all(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::pair<double, Index>> order;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (j == i) continue;
      double d2 = 0;
      for (int d = 0; d < 3; ++d) {
        const double t = double(points[i][d]) - double(points[j][d]);
        d2 += t * t;
      }
      order.emplace_back(d2, Index(j));
    }
    std::sort(order.begin(), order.end());
    for (std::size_t j = 0; j < k; ++j) all[i].push_back(order[j].second);
  }
  return all;
}

}  // namespace

TEST_CASE("degenerate: k nearest with large groups of equal points are exact") {
  // Groups larger and smaller than k+1, interleaved with distinct points in the input
  // order, so that the ties by index mix the groups.
  Random random(11);
  const Vec3 a(0.25f, 0.5f, 0.75f), b(0.5f, 0.5f, 0.5f), c(0.1f, 0.9f, 0.3f);
  std::vector<Vec3> points;
  for (int i = 0; i < 700; ++i) {
    const double u = random.uniform();
    if (u < 0.45) points.push_back(a);
    else if (u < 0.6) points.push_back(b);
    else if (u < 0.62) points.push_back(c);
    else points.emplace_back(float(random.uniform()), float(random.uniform()), float(random.uniform()));
  }
  for (std::size_t k : {4, 15, 30, 70}) {  // 70: beyond the grid, through the tree
    INFO("k = " << k);
    const IndexLists found = k_nearest_neighbors(points, int(k));
    const auto expected = brute_force_neighbors(points, k);
    REQUIRE(found.size() == points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::vector<Index> list(found[i].begin(), found[i].end());
      REQUIRE(list == expected[i]);
    }
  }
}

TEST_CASE("degenerate: 200,000 copies of one point and 20 others run in linear time") {
  Random random(3);
  std::vector<Vec3> points(200000, Vec3(0.3f, 0.3f, 0.3f));
  for (std::size_t i = 0; i < 20; ++i)
    points[i * 9973] = Vec3(float(random.uniform()), float(random.uniform()), float(random.uniform()));
  const Result result = extract_feature_lines(points, Parameters{});
  REQUIRE(result.segment_of_point.size() == points.size());
  // Equal points have equal neighbourhoods: one normal, one segment.
  const Index segment = result.segment_of_point[1];
  for (std::size_t i = 1; i < points.size(); ++i)
    if (i % 9973 != 0) REQUIRE(result.segment_of_point[i] == segment);
}

TEST_CASE("degenerate: messages for clouds without a surface") {
  SECTION("exactly collinear points, at any scale and offset") {
    Random random(5);
    std::vector<Vec3> line;
    for (int i = 0; i < 5000; ++i) {
      const float t = float(random.uniform());
      line.emplace_back(t, 2 * t, 3 * t);
    }
    for (const auto& [scale, offset] : {std::pair{1.0, 0.0}, {1e30, 0.0}, {1e-30, 0.0},
                                        {1e-40, 0.0}, {1.0, 1e6}}) {
      INFO("scale " << scale << ", offset " << offset);
      CHECK_THAT(invalid_input_message(transformed(line, scale, offset)),
                 Catch::Contains("the points are collinear"));
    }
  }
  SECTION("all points equal") {
    CHECK_THAT(invalid_input_message(std::vector<Vec3>(1000, Vec3(1e30f, -2, 3))),
               Catch::Contains("all points of the cloud coincide"));
  }
  SECTION("too few points: the number needed is k+1, for any k") {
    Parameters p;
    p.segmentation.k = 15;
    const auto cloud = cube_points(15);
    CHECK_THAT(invalid_input_message(cloud, p),
               Catch::Contains("has 15 points; at least k+1 = 16 are needed"));
    p.segmentation.k = 1000;  // the largest k validate() accepts
    CHECK_THAT(invalid_input_message(cloud, p), Catch::Contains("k+1 = 1001"));
    p.segmentation.k = INT_MAX;  // out of range: named, and no overflow
    CHECK_THAT(invalid_input_message(cloud, p), Catch::Contains("--k") && Catch::Contains("2147483647"));
  }
  SECTION("k+1 points are enough, even when the noise asks for 2k neighbours") {
    Parameters p;
    p.segmentation.k = 15;
    for (std::size_t n : {16, 17, 30}) {
      INFO(n << " points");
      CHECK(invalid_input_message(cube_points(n, n), p) == "");
    }
  }
}

TEST_CASE("degenerate: a cube gives the same lines at any scale") {
  const auto unit = cube_points(10000);
  const Result reference = extract_feature_lines(unit, Parameters{});
  REQUIRE(reference.lines.n_edges() > 0);
  for (double scale : {1e30, 1e-30, 0x1.0p100, 0x1.0p-100, 1e12}) {
    INFO("scale " << scale);
    const Result scaled = extract_feature_lines(transformed(unit, scale, 0), Parameters{});
    CHECK(scaled.lines.n_vertices() == reference.lines.n_vertices());
    CHECK(scaled.lines.n_edges() == reference.lines.n_edges());
    // The same vertices, up to the scale (and the rounding of the scaled cloud).
    std::size_t matched = 0;
    for (auto v : scaled.lines.vertices()) {
      const auto w = reference.lines.vertex_handle(v.idx());
      if (!w.is_valid()) continue;
      const Vec3 back = scaled.lines.point(v) / float(scale);
      matched += (back - reference.lines.point(w)).norm() < 1e-4f;
    }
    CHECK(matched == reference.lines.n_vertices());
  }
}

/// A cube of edge 1024 sampled on a grid of 1/8 (exact in float around 0 and around 1e6,
/// where the float spacing is 1/16), its true edges, and the tolerance (2 mean spacings).
struct BigCube {
  std::vector<Vec3> points;
  std::vector<LineSegment> truth;
  double tau = 0;
};

BigCube big_cube() {
  const tools::Shape shape = tools::make_cube(1024);
  BigCube cube;
  cube.points = rounded(tools::sample_surface(shape.mesh, 10000, 7), 0.125);
  cube.truth = tools::sharp_segments(shape);
  cube.tau = 2 * tools::mean_spacing(shape.mesh, 10000);
  return cube;
}

std::vector<LineSegment> shifted(std::vector<LineSegment> segments, float offset) {
  for (LineSegment& s : segments) {
    s.a += Vec3(offset, offset, offset);
    s.b += Vec3(offset, offset, offset);
  }
  return segments;
}

TEST_CASE("degenerate: a cube gives the same lines at an offset of 1e6") {
  const BigCube cube = big_cube();
  const Result near = extract_feature_lines(cube.points, Parameters{});
  const Result far = extract_feature_lines(transformed(cube.points, 1, 1e6), Parameters{});
  const auto far_truth = shifted(cube.truth, 1e6f);
  const tools::Score near_score = tools::score_lines(near.lines, cube.truth, cube.tau);
  const tools::Score far_score = tools::score_lines(far.lines, far_truth, cube.tau);
  INFO("near: " << near.lines.n_vertices() << " vertices, recall " << near_score.recall
                << "; far: " << far.lines.n_vertices() << " vertices, recall "
                << far_score.recall);
  CHECK(tools::max_vertex_distance(far.lines, far_truth) <= cube.tau);
  CHECK(far_score.recall >= 0.9);
  CHECK(far_score.components == near_score.components);
  CHECK(far_score.open_ends == near_score.open_ends);
  CHECK(far_score.junctions == near_score.junctions);
  // At unit size (a power of two smaller: the same floats but for the exponent).
  const Result unit = extract_feature_lines(transformed(cube.points, 1.0 / 1024, 0), Parameters{});
  CHECK(unit.lines.n_vertices() == near.lines.n_vertices());
  CHECK(unit.lines.n_edges() == near.lines.n_edges());
}

TEST_CASE("degenerate: two cube scans 1e6 apart both get their lines") {
  const BigCube cube = big_cube();
  std::vector<Vec3> both = cube.points;
  const auto far = transformed(cube.points, 1, 1e6);
  both.insert(both.end(), far.begin(), far.end());
  std::vector<LineSegment> truth = cube.truth;
  const auto far_truth = shifted(cube.truth, 1e6f);
  truth.insert(truth.end(), far_truth.begin(), far_truth.end());
  const Result result = extract_feature_lines(both, Parameters{});
  const tools::Score score = tools::score_lines(result.lines, truth, cube.tau);
  INFO(result.lines.n_vertices() << " vertices, recall " << score.recall);
  CHECK(tools::max_vertex_distance(result.lines, truth) <= cube.tau);
  CHECK(score.recall >= 0.9);
}

TEST_CASE("degenerate: thin slabs, lattices and subnormal coordinates finish cleanly") {
  Random random(9);
  SECTION("a slab 1e-9 thick: a plane, no lines") {
    std::vector<Vec3> slab;
    for (int i = 0; i < 20000; ++i)
      slab.emplace_back(float(random.uniform()), float(random.uniform()),
                        float(1e-9 * random.uniform()));
    const Result result = extract_feature_lines(slab, Parameters{});
    CHECK(result.lines.n_edges() == 0);
  }
  SECTION("a 30 x 30 x 30 lattice: a volume; whatever lines, about inside it") {
    std::vector<Vec3> lattice;
    for (int x = 0; x < 30; ++x)
      for (int y = 0; y < 30; ++y)
        for (int z = 0; z < 30; ++z) lattice.emplace_back(float(x), float(y), float(z));
    const Result result = extract_feature_lines(lattice, Parameters{});
    REQUIRE(result.segment_of_point.size() == lattice.size());
    for (auto v : result.lines.vertices())
      for (int d = 0; d < 3; ++d) {
        REQUIRE(result.lines.point(v)[d] >= -3);  // within 10% of the size
        REQUIRE(result.lines.point(v)[d] <= 32);
      }
  }
  SECTION("a cube at 1e-40 (subnormal floats): lines, inside the cube") {
    const Result result =
        extract_feature_lines(transformed(cube_points(10000), 1e-40, 0), Parameters{});
    CHECK(result.lines.n_edges() > 0);
    for (auto v : result.lines.vertices())
      for (int d = 0; d < 3; ++d) REQUIRE(std::abs(double(result.lines.point(v)[d])) <= 0.51e-40);
  }
}

TEST_CASE("degenerate: branch depths with an extreme LONG_BRANCH") {
  using fixtures::make_graph;
  SECTION("a path of 20,000 edges: exact") {
    const FeatureGraph g = make_graph(20001, fixtures::path_range(0, 20000));
    CHECK(branch_depth(g, 0, 1, 1000000) == 20000);
    CHECK(branch_depth(g, 10000, 10001, 1000000) == 10000);
  }
  SECTION("a binary tree of 32,767 vertices: exact") {
    std::vector<Edge> edges;
    for (Index v = 1; v < 32767; ++v) edges.push_back({(v - 1) / 2, v});
    const FeatureGraph g = make_graph(32767, edges);
    CHECK(branch_depth(g, 0, 1, 1000000) == 14);  // 0 -> 1 -> ... -> a leaf at depth 14
  }
  SECTION("a 30 x 30 grid (cycles everywhere): a simple path, found at once") {
    std::vector<Edge> edges;
    const auto at = [](Index x, Index y) { return y * 30 + x; };
    for (Index y = 0; y < 30; ++y)
      for (Index x = 0; x < 30; ++x) {
        if (x + 1 < 30) edges.push_back({at(x, y), at(x + 1, y)});
        if (y + 1 < 30) edges.push_back({at(x, y), at(x, y + 1)});
      }
    const FeatureGraph g = make_graph(900, edges);
    const int depth = branch_depth(g, at(15, 15), at(16, 15), 1000000);
    CHECK(depth >= 30);  // at least across the grid
    CHECK(depth <= 899);
    CHECK(branch_depth(g, at(15, 15), at(16, 15), 5) == 5);  // small caps: exact
    // No branch reaches LONG_BRANCH, so Algorithm 2 removes nothing, at every vertex.
    CHECK(prune_short_branches(g, 1000000).edges() == g.edges());
    CHECK(prune_short_branches(g, 5).edges() == g.edges());
  }
  SECTION("the pipeline with the largest LONG_BRANCH, deterministic over thread counts") {
    Parameters p;
    p.graph.long_branch = 50;  // the largest validate() accepts; the functions above take any
    p.threads = 1;
    const auto cloud = cube_points(4000);
    const Result one = extract_feature_lines(cloud, p);
    p.threads = 2;
    const Result two = extract_feature_lines(cloud, p);
    REQUIRE(one.lines.n_vertices() == two.lines.n_vertices());
    for (auto v : one.lines.vertices())
      REQUIRE(one.lines.point(v) == two.lines.point(two.lines.vertex_handle(v.idx())));
  }
}

TEST_CASE("degenerate: step 7's library-only settings at the ends of their ranges finish cleanly") {
  // Each setting at the two ends validate() accepts, on a clean and a noisy part: no
  // program error (a loop edge, an absent vertex) from any combination of the steps left.
  // The phone's lines have ends near other lines, which the joins and cuts work on.
  const std::vector<Vec3> clean = tools::sample_surface(tools::make_phone().mesh, 4000, 7);
  const std::vector<Vec3> noisy = tools::sample_surface(tools::make_phone().mesh, 4000, 7, 0.003);
  using Setter = void (*)(PolishParameters&, bool);
  const std::vector<std::pair<const char*, Setter>> settings = {
      {"short_ending_long_branch", [](PolishParameters& p, bool high) { p.short_ending_long_branch = high ? 1000 : 1; }},
      {"merge_radius_factor", [](PolishParameters& p, bool high) { p.merge_radius_factor = high ? 1000 : 0; }},
      {"max_short_cycle_edges", [](PolishParameters& p, bool high) { p.max_short_cycle_edges = high ? 1000 : 0; }},
      {"doubled_tail_factor", [](PolishParameters& p, bool high) { p.doubled_tail_factor = high ? 1000 : 0; }},
      {"junction_shift_factor", [](PolishParameters& p, bool high) { p.junction_shift_factor = high ? 1000 : 0; }},
      {"junction_line_tolerance", [](PolishParameters& p, bool high) { p.junction_line_tolerance = high ? 1000 : 0; }},
      {"end_join_factor", [](PolishParameters& p, bool high) { p.end_join_factor = high ? 1000 : 0; }},
      {"max_spike_angle_degrees", [](PolishParameters& p, bool high) { p.max_spike_angle_degrees = high ? 180 : 0; }},
      // Item 8 with no hops excluded and the widest reach: ends near their own lines.
      {"max_short_cycle_edges, end_join_factor 1000",
       [](PolishParameters& p, bool high) {
         p.max_short_cycle_edges = high ? 1000 : 0;
         p.end_join_factor = 1000;
       }},
  };
  for (const auto& [name, set] : settings)
    for (bool high : {false, true})
      for (const auto* cloud : {&clean, &noisy}) {
        INFO(name << (high ? " at its maximum" : " at its minimum")
                  << (cloud == &noisy ? ", noisy phone" : ", clean phone"));
        Parameters p;
        set(p.polish, high);
        REQUIRE_NOTHROW(validate(p));
        CHECK_NOTHROW(extract_feature_lines(*cloud, p));
      }
}
