// Step 7 (ours): polish, refine_vertices, merge_close_vertices, break_short_cycles, close_gaps,
// remove_spikes_at_junctions, slide_junctions_to_corners, median_edge_length, and the noise
// estimate behind NormalEstimation::automatic.
#include "featurelines/clean_up.h"
#include "featurelines/close_gaps.h"
#include "featurelines/empty_space.h"
#include "featurelines/errors.h"
#include "featurelines/polish.h"
#include "featurelines/refine_vertices.h"
#include "featurelines/segment_graph.h"
#include "featurelines/segmentation.h"
#include "graph_fixtures.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <stdexcept>
#include <vector>

using namespace featurelines;
using fixtures::concat;
using fixtures::make_graph;
using fixtures::path;
using fixtures::path_range;
using fixtures::sorted;

using featurelines::testing::Random;

namespace {

Vec3 P(double x, double y, double z = 0) { return Vec3(float(x), float(y), float(z)); }

double distance(const Vec3& a, const Vec3& b) { return double((a - b).norm()); }

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

/// Positions `first`, `first + step`, ... on the line from `start`.
void put_line(std::vector<Vec3>& positions, Index first, int count, const Vec3& start,
              const Vec3& step) {
  for (int i = 0; i < count; ++i) positions[first + Index(i)] = start + step * float(i);
}

/// Whether the graph (on its present vertices) is connected and has no cycle.
bool is_tree(const FeatureGraph& g) {
  std::size_t count = 0;
  connected_components(g, &count);
  return count == 1 && g.edge_count() + 1 == g.vertex_count();
}

}  // namespace

// ---------------------------------------------------------------------------------------
// close_gaps

TEST_CASE("close gaps: two collinear chains facing each other") {
  // Chain 0-1-2-3 on the x axis ends at x = 3 pointing +x; chain 4-5-6-7 starts at 3 + gap
  // pointing -x back at it.
  GapClosingParameters parameters;
  parameters.max_gap = 2.0;
  auto make = [](double gap, std::vector<Vec3>& positions) {
    positions.assign(8, Vec3(0, 0, 0));
    put_line(positions, 0, 4, P(0, 0), P(1, 0));
    put_line(positions, 4, 4, P(3 + gap, 0), P(1, 0));
    return make_graph(positions, concat(path_range(0, 3), path_range(4, 7)));
  };
  SECTION("a gap shorter than max_gap is joined directly") {
    std::vector<Vec3> positions;
    const FeatureGraph g = make(1.5, positions);
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == sorted(concat(g.edges(), path({3, 4}))));
    CHECK(r.slot_count() == 8);
    CHECK(same_bits(r.positions(), positions));  // no new vertex, nothing moved
  }
  SECTION("a gap longer than max_gap stays open") {
    std::vector<Vec3> positions;
    const FeatureGraph g = make(2.5, positions);
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == g.edges());
    CHECK(r.slot_count() == 8);
  }
}

TEST_CASE("close gaps: ends stopping short of a right-angle corner meet at a new corner") {
  // Chain 0..3 along y = 0 from x = -4 to its end 3 at (-1, 0); chain 4..7 along x = 0 from
  // y = 4 down to its end 7 at (0, 1). The corner is the origin.
  std::vector<Vec3> positions(8);
  put_line(positions, 0, 4, P(-4, 0), P(1, 0));
  put_line(positions, 4, 4, P(0, 4), P(0, -1));
  const FeatureGraph g = make_graph(positions, concat(path_range(0, 3), path_range(4, 7)));
  GapClosingParameters parameters;
  parameters.max_gap = 3.0;
  const FeatureGraph r = close_gaps(g, parameters);
  REQUIRE(r.slot_count() == 9);
  CHECK(distance(r.position(8), P(0, 0)) < 1e-5);
  CHECK(same_bits(std::vector<Vec3>(r.positions().begin(), r.positions().end() - 1), positions));
  CHECK(r.edges() == sorted(concat(g.edges(), path({3, 8, 7}))));
  CHECK(r.degree(8) == 2);
}

TEST_CASE("close gaps: an end whose ray hits the middle of a line joins it (T-junction)") {
  // Line 0..10 along the x axis from -5 to 5; chain 11..13 comes down x = 0 and ends at
  // 13 = (0, 1.5), pointing at vertex 5 = (0, 0).
  std::vector<Vec3> positions(14);
  put_line(positions, 0, 11, P(-5, 0), P(1, 0));
  put_line(positions, 11, 3, P(0, 3.5), P(0, -1));
  const FeatureGraph g = make_graph(positions, concat(path_range(0, 10), path_range(11, 13)));
  GapClosingParameters parameters;
  parameters.max_gap = 2.0;
  const FeatureGraph r = close_gaps(g, parameters);
  CHECK(r.edges() == sorted(concat(g.edges(), path({5, 13}))));
  CHECK(r.degree(5) == 3);
  CHECK(r.slot_count() == 14);
}

TEST_CASE("close gaps: two chains side by side pointing away from each other stay apart") {
  // Chain 0..3 along y = 0 with its end 0 at the origin pointing -x; chain 4..7 along
  // y = 1 with its end 4 at (1, 1) pointing +x. The ends are 1.41 apart, within max_gap.
  std::vector<Vec3> positions(8);
  put_line(positions, 0, 4, P(0, 0), P(1, 0));
  put_line(positions, 4, 4, P(1, 1), P(-1, 0));
  const FeatureGraph g = make_graph(positions, concat(path_range(0, 3), path_range(4, 7)));
  GapClosingParameters parameters;
  parameters.max_gap = 2.0;
  const FeatureGraph r = close_gaps(g, parameters);
  CHECK(r.edges() == g.edges());
  CHECK(r.slot_count() == 8);
}

TEST_CASE("close gaps: a chain's end is never joined to its own nearby vertices") {
  // A hook: 0 = (0,0), 1 = (2,0), 2 = (2,2), 3 = (0,2), end 4 = (0,0.8). With one direction
  // edge the end 4 points -y straight at the other end 0, 0.8 away, 4 edges along the chain
  // (within the 2 * 1 + 2 = 4 excluded hops).
  std::vector<Vec3> positions = {P(0, 0), P(2, 0), P(2, 2), P(0, 2), P(0, 0.8)};
  GapClosingParameters parameters;
  parameters.max_gap = 3.0;
  parameters.direction_edges = 1;
  SECTION("one chain: unchanged") {
    const FeatureGraph g = make_graph(positions, path({0, 1, 2, 3, 4}));
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == g.edges());
    CHECK(r.slot_count() == 5);
  }
  SECTION("control: the same positions as two chains are joined") {
    const FeatureGraph g = make_graph(positions, concat(path({0, 1, 2}), path({3, 4})));
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == sorted(concat(g.edges(), path({0, 4}))));
    CHECK(r.slot_count() == 5);
  }
}

namespace {

/// All the close_gaps scenes above, side by side (each shifted far from the others).
FeatureGraph close_gaps_scene() {
  std::vector<Vec3> positions(8 + 8 + 14, Vec3(0, 0, 0));
  put_line(positions, 0, 4, P(0, 0), P(1, 0));
  put_line(positions, 4, 4, P(4.5, 0), P(1, 0));
  put_line(positions, 8, 4, P(-4, 100), P(1, 0));
  put_line(positions, 12, 4, P(0, 104), P(0, -1));
  put_line(positions, 16, 11, P(-5, 200), P(1, 0));
  put_line(positions, 27, 3, P(0, 203.5), P(0, -1));
  std::vector<Edge> edges = concat(path_range(0, 3), path_range(4, 7));
  edges = concat(edges, concat(path_range(8, 11), path_range(12, 15)));
  edges = concat(edges, concat(path_range(16, 26), path_range(27, 29)));
  return make_graph(positions, edges);
}

}  // namespace

TEST_CASE("close gaps: max_gap 0 leaves the graph unchanged") {
  const FeatureGraph g = close_gaps_scene();
  const FeatureGraph r = close_gaps(g, GapClosingParameters{});
  CHECK(r.edges() == g.edges());
  CHECK(r.slot_count() == g.slot_count());
  CHECK(same_bits(r.positions(), g.positions()));
}

TEST_CASE("close gaps: bad input throws InvalidInput") {
  const FeatureGraph g = close_gaps_scene();
  GapClosingParameters parameters;
  parameters.max_gap = -1;
  CHECK_THROWS_AS(close_gaps(g, parameters), InvalidInput);
  parameters.max_gap = 2.0;
  parameters.direction_edges = 0;
  CHECK_THROWS_AS(close_gaps(g, parameters), InvalidInput);
}

TEST_CASE("close gaps: deterministic") {
  GapClosingParameters parameters;
  parameters.max_gap = 3.0;
  const FeatureGraph ga = close_gaps(close_gaps_scene(), parameters);
  const FeatureGraph gb = close_gaps(close_gaps_scene(), parameters);
  CHECK(ga.edges() == gb.edges());
  CHECK(same_bits(ga.positions(), gb.positions()));
  // The three scenes were all closed: one direct edge, one corner, one T-junction.
  CHECK(ga.slot_count() == 31);
  CHECK(ga.edge_count() == 6 + 6 + 12 + 1 + 2 + 1);
}

// ---------------------------------------------------------------------------------------
// median_edge_length

TEST_CASE("median edge length: of a small graph") {
  // Edges of lengths 1, 2, 3 (and a removed vertex with a long edge that no longer counts).
  std::vector<Vec3> positions = {P(0, 0), P(1, 0), P(3, 0), P(3, 3), P(100, 0)};
  FeatureGraph g = make_graph(positions, concat(path({0, 1, 2, 3}), path({3, 4})));
  CHECK(median_edge_length(g) == Approx(3.0));  // lengths 1, 2, 3, 97
  g.remove_vertex(4);
  CHECK(median_edge_length(g) == Approx(2.0));
  CHECK(median_edge_length(FeatureGraph(positions)) == 0.0);
}

// ---------------------------------------------------------------------------------------
// merge_close_vertices

TEST_CASE("merge close vertices: two parallel chains along one crease become one") {
  // Chain 0..4 at (i, 0), chain 5..9 at (i, 0.1).
  std::vector<Vec3> positions(10);
  put_line(positions, 0, 5, P(0, 0), P(1, 0));
  put_line(positions, 5, 5, P(0, 0.1), P(1, 0));
  const FeatureGraph g = make_graph(positions, concat(path_range(0, 4), path_range(5, 9)));
  SECTION("radius 0.3: one chain at the means") {
    const FeatureGraph r = merge_close_vertices(g, 0.3);
    CHECK(r.vertex_count() == 5);
    CHECK(r.edge_count() == 4);
    CHECK(r.edges() == sorted(path_range(0, 4)));
    for (Index i = 0; i < 5; ++i) {
      INFO("vertex " << i);
      CHECK(r.has_vertex(i));
      CHECK_FALSE(r.has_vertex(i + 5));
      CHECK(distance(r.position(i), P(i, 0.05)) < 1e-6);
    }
  }
  SECTION("radius 0 leaves it unchanged") {
    const FeatureGraph r = merge_close_vertices(g, 0.0);
    CHECK(r.edges() == g.edges());
    CHECK(r.vertex_count() == 10);
    CHECK(same_bits(r.positions(), positions));
  }
}

TEST_CASE("merge close vertices: clusters never chain along a line") {
  // 11 vertices every 0.2: a chained merge would collapse them all into one.
  std::vector<Vec3> positions(11);
  put_line(positions, 0, 11, P(0, 0), P(0.2, 0));
  const FeatureGraph g = make_graph(positions, path_range(0, 10));
  const FeatureGraph r = merge_close_vertices(g, 0.3);
  CHECK(r.vertex_count() >= 6);
  CHECK(is_tree(r));
  for (Index v : r.vertices()) CHECK(r.degree(v) <= 2);  // still a chain
}

// ---------------------------------------------------------------------------------------
// break_short_cycles

TEST_CASE("break short cycles: a triangle loses its longest edge") {
  const std::vector<Vec3> positions = {P(0, 0), P(1, 0), P(0, 2)};
  const FeatureGraph g = make_graph(positions, path({0, 1, 2, 0}));
  const FeatureGraph r = break_short_cycles(g, 12);
  CHECK(r.edges() == sorted(path({1, 0, 2})));  // (1, 2) of length sqrt 5 went
  CHECK(r.vertex_count() == 3);
  SECTION("max_cycle_edges below 3 leaves it") {
    CHECK(break_short_cycles(g, 2).edges() == g.edges());
  }
}

TEST_CASE("break short cycles: thin long cycles break but round and long ones stay") {
  SECTION("two parallel chains 0.01 apart joined at both ends (10 edges)") {
    std::vector<Vec3> positions(10);
    put_line(positions, 0, 5, P(0, 0), P(1, 0));
    put_line(positions, 5, 5, P(0, 0.01), P(1, 0));
    const auto chains = concat(path_range(0, 4), path_range(5, 9));
    const FeatureGraph g =
        make_graph(positions, concat(chains, concat(path({0, 5}), path({4, 9}))));
    REQUIRE(g.edge_count() == 10);
    const FeatureGraph r = break_short_cycles(g, 12);
    CHECK(r.edge_count() == 9);
    CHECK(is_tree(r));
    SECTION("longer than max_cycle_edges: stays") {
      CHECK(break_short_cycles(g, 9).edges() == g.edges());
      CHECK(break_short_cycles(g, 10).edge_count() == 9);
    }
  }
  SECTION("a regular 10-gon stays") {
    std::vector<Vec3> positions;
    for (int i = 0; i < 10; ++i)
      positions.push_back(P(std::cos(2 * M_PI * i / 10), std::sin(2 * M_PI * i / 10)));
    const FeatureGraph g = make_graph(positions, concat(path_range(0, 9), path({9, 0})));
    CHECK(break_short_cycles(g, 12).edges() == g.edges());
  }
}

// ---------------------------------------------------------------------------------------
// remove_spikes_at_junctions

TEST_CASE("spikes at junctions: a chain that reaches the corner over another crease") {
  // The corner of a cube at the origin: creases along x (0-1-2), y (3-4) and z (5-6).
  // The y chain's last vertex 4 joins 7, which lies on the x crease, and 7 joins the corner:
  // the line runs out along x and folds back (the angle at 7 is 51 degrees).
  const std::vector<Vec3> positions = {P(0, 0), P(1, 0), P(2, 0),  P(0, 2), P(0, 1),
                                       P(0, 0, 1), P(0, 0, 2), P(0.8, 0)};
  std::vector<Edge> edges = concat(path({0, 1, 2}), concat(path({3, 4}), path({0, 5, 6})));
  edges = concat(edges, path({4, 7, 0}));
  const FeatureGraph g = make_graph(positions, edges);
  REQUIRE(g.degree(0) == 3);
  const FeatureGraph r = remove_spikes_at_junctions(g, 60);
  CHECK_FALSE(r.has_vertex(7));
  CHECK(r.has_edge(4, 0));  // the y chain ends at the corner now
  CHECK(r.degree(0) == 3);
  CHECK(r.edge_count() == g.edge_count() - 1);
  SECTION("a wide angle is a line going on: kept") {
    CHECK(remove_spikes_at_junctions(g, 40).edges() == g.edges());
  }
}

TEST_CASE("spikes at junctions: a fold two edges from the junction goes, and the one it leaves") {
  // Junction 0 (creases along x: 0-1-2, z: 0-3-4); the y chain 5-6 reaches it over 7 and 8,
  // both on the x crease: at 8 the line folds back (32 degrees), two edges from 0; once 8 is
  // gone, 7 is the fold next to the junction (51 degrees).
  const std::vector<Vec3> positions = {P(0, 0),      P(1, 0),   P(2, 0),
                                       P(0, 0, 1),   P(0, 0, 2), P(0, 1.5),
                                       P(0, 0.5),    P(0.4, 0),  P(0.8, 0)};
  std::vector<Edge> edges = concat(path({0, 1, 2}), path({0, 3, 4}));
  edges = concat(edges, path({5, 6, 8, 7, 0}));
  const FeatureGraph g = make_graph(positions, edges);
  const FeatureGraph r = remove_spikes_at_junctions(g, 60);
  CHECK_FALSE(r.has_vertex(8));
  CHECK_FALSE(r.has_vertex(7));
  CHECK(r.has_edge(6, 0));
  CHECK(r.degree(0) == 3);
}

TEST_CASE("spikes at junctions: a sharp corner of two creases alone stays") {
  // Two creases meeting at 30 degrees at vertex 2, no third crease: a real corner.
  const double a = 30 * M_PI / 180;
  const std::vector<Vec3> positions = {P(2, 0), P(1, 0), P(0, 0), P(std::cos(a), std::sin(a)),
                                       P(2 * std::cos(a), 2 * std::sin(a))};
  const FeatureGraph g = make_graph(positions, path({0, 1, 2, 3, 4}));
  CHECK(remove_spikes_at_junctions(g, 60).edges() == g.edges());
  SECTION("the same corner next to a junction of two other chains stays too: the angle is at "
          "the junction, not at a degree-2 vertex") {
    std::vector<Vec3> more = positions;
    more.push_back(P(0, -1));
    const FeatureGraph h = make_graph(more, concat(path({0, 1, 2, 3, 4}), path({2, 5})));
    CHECK(remove_spikes_at_junctions(h, 60).edges() == h.edges());
  }
}

// ---------------------------------------------------------------------------------------
// slide_junctions_to_corners

TEST_CASE("slide junctions: a chain attached short of the corner slides into it") {
  // Corner 0 of creases along x (0-1-2), z (0-3-4) and y (5-6); the y chain's end 6 is
  // attached to 1, one edge along x from the corner, though it is nearer to the corner.
  const std::vector<Vec3> positions = {P(0, 0),    P(1, 0), P(2, 0),  P(0, 0, 1),
                                       P(0, 0, 2), P(0, 2), P(0, 0.9)};
  const FeatureGraph g =
      make_graph(positions, concat(concat(path({0, 1, 2}), path({0, 3, 4})), path({5, 6, 1})));
  const FeatureGraph r = slide_junctions_to_corners(g);
  CHECK(r.has_edge(6, 0));
  CHECK_FALSE(r.has_edge(6, 1));
  CHECK(r.degree(0) == 3);  // the junction is the corner now
  CHECK(r.degree(1) == 2);  // and the x chain runs straight through 1
  CHECK(r.edge_count() == g.edge_count());
}

TEST_CASE("slide junctions: a perpendicular T and a chain through the corner stay") {
  // A stem 3-4 meets the line 0-1-2 at 1 square on: nearer to 1 than to 0 or 2.
  const std::vector<Vec3> positions = {P(-1, 0), P(0, 0), P(1, 0), P(0, 2), P(0, 1)};
  const FeatureGraph g = make_graph(positions, concat(path({0, 1, 2}), path({3, 4, 1})));
  CHECK(slide_junctions_to_corners(g).edges() == g.edges());
}

// ---------------------------------------------------------------------------------------
// refine_vertices

namespace {

/// A grid (spacing 1, n x n) on the floor z = 0 with x >= 0, and a second grid sharing the
/// crease x = z = 0 in the direction (-cos a, 0, sin a) from it, a = 180 - `angle` degrees
/// (angle 90: the wall x = 0, z >= 0). Floor points first (index y * n + x), then the
/// second plane (index n * n + y * (n - 1) + t - 1).
struct TwoPlanes {
  std::vector<Vec3> points;
  FirstOrderSegmentation step1;
  SegmentGraph g_all;
  int n = 0;
  /// Segments: 0 the floor without the crease, 1 the other plane, 2 + y the crease point y.
  Index crease_segment(int y) const { return Index(2 + y); }
};

TwoPlanes two_planes(int n, double angle_degrees) {
  TwoPlanes s;
  s.n = n;
  const double a = (180.0 - angle_degrees) * M_PI / 180.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) s.points.push_back(P(x, y, 0));
  for (int y = 0; y < n; ++y)
    for (int t = 1; t < n; ++t) s.points.push_back(P(t * std::cos(a), y, t * std::sin(a)));
  // k = 4: every point's 4 nearest neighbours are its grid neighbours at distance 1 (ties
  // at sqrt 2 on the grid borders only), so the normals away from the crease are exact.
  const IndexLists knn = k_nearest_neighbors(s.points, 4);
  s.step1.one_rings = one_ring_neighborhoods(s.points, knn);
  s.step1.normals = estimate_normals(s.points, s.step1.one_rings);
  Segmentation& seg = s.step1.segmentation;
  seg.segment_size.assign(std::size_t(2 + n), 0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) seg.segment_of_point.push_back(x == 0 ? Index(2 + y) : 0);
  seg.segment_of_point.resize(s.points.size(), 1);
  for (Index id : seg.segment_of_point) ++seg.segment_size[id];
  s.g_all = build_segment_graph(s.points, s.step1.one_rings, seg, 10);
  return s;
}

}  // namespace

TEST_CASE("refine vertices: a vertex off a right-angle crease moves onto it") {
  const TwoPlanes s = two_planes(11, 90.0);
  REQUIRE(s.g_all.vertex_count() == std::size_t(2 + s.n));
  REQUIRE(s.g_all.is_large[0]);
  REQUIRE(s.g_all.is_large[1]);
  REQUIRE_FALSE(s.g_all.is_large[s.crease_segment(5)]);
  const Index v = s.crease_segment(5), w = s.crease_segment(4);
  const Index corner = Index(s.g_all.vertex_count());  // a slot after the segments
  std::vector<Vec3> positions = s.g_all.representative_point;
  positions[v] = P(0.5, 5.2, 0.6);  // 0.78 off the crease
  positions[w] = P(0.8, 4.0, 0.0);  // 0.8 off, on the floor
  positions.push_back(P(0.7, 4.5, 0.7));
  const FeatureGraph start = make_graph(positions, {{v, w}, {v, corner}, {0, corner}});
  // (0, corner): a large segment's vertex, never moved.
  FeatureGraph graph = start;
  RefinementParameters parameters;
  parameters.min_crease_angle_degrees = 21.0;
  refine_vertices(graph, s.points, s.step1, s.g_all, parameters);
  CHECK(graph.has_vertex(v));
  CHECK(graph.has_vertex(w));
  CHECK(graph.edge_count() == 3);
  INFO("v at " << graph.position(v) << ", w at " << graph.position(w));
  CHECK(std::abs(graph.position(v)[0]) < 1e-3);
  CHECK(std::abs(graph.position(v)[2]) < 1e-3);
  CHECK(graph.position(v)[1] == Approx(5.2).margin(1e-3));
  CHECK(distance(graph.position(w), P(0, 4, 0)) < 1e-3);
  SECTION("corner slots and large segments stay where they are") {
    CHECK(graph.position(corner) == P(0.7, 4.5, 0.7));
    CHECK(graph.position(0) == positions[0]);
  }
  SECTION("deterministic") {
    FeatureGraph again = start;
    refine_vertices(again, s.points, s.step1, s.g_all, parameters);
    CHECK(same_bits(graph.positions(), again.positions()));
  }
}

TEST_CASE("refine vertices: a vertex on too shallow a crease is removed") {
  // The two planes meet at 10 degrees between their normals.
  const TwoPlanes s = two_planes(11, 180.0 - 10.0);
  const Index v = s.crease_segment(5), w = s.crease_segment(6);
  const Index corner = Index(s.g_all.vertex_count());
  std::vector<Vec3> positions = s.g_all.representative_point;
  positions.push_back(P(0.3, 6.5, 0.1));
  FeatureGraph graph = make_graph(positions, {{v, w}, {w, corner}});
  SECTION("min_crease_angle_degrees 21: both crease vertices go, the corner stays") {
    RefinementParameters parameters;
    parameters.min_crease_angle_degrees = 21.0;
    refine_vertices(graph, s.points, s.step1, s.g_all, parameters);
    CHECK_FALSE(graph.has_vertex(v));
    CHECK_FALSE(graph.has_vertex(w));
    CHECK(graph.has_vertex(corner));
    CHECK(graph.position(corner) == P(0.3, 6.5, 0.1));
  }
  SECTION("min_crease_angle_degrees 0 keeps every vertex") {
    RefinementParameters parameters;
    parameters.min_crease_angle_degrees = 0.0;
    refine_vertices(graph, s.points, s.step1, s.g_all, parameters);
    CHECK(graph.has_vertex(v));
    CHECK(graph.has_vertex(w));
    CHECK(graph.edge_count() == 2);
  }
}

TEST_CASE("refine vertices: the two-scale angle decides where two parallel planes outnumber "
          "the face across the crease") {
  // A right-angle crease whose floor is two large segments (the column x = 1 and x >= 2)
  // and whose wall near the crease (t <= 3, within the 3 rings the planes are fitted in) is
  // one-point segments: the best-supported large segments are both floor, parallel, as two
  // strips of one cylinder are on a curved part. The two-scale test sees the right angle.
  TwoPlanes s = two_planes(11, 90.0);
  const int n = s.n;
  Segmentation& seg = s.step1.segmentation;
  const Index strip = Index(2 + n);  // the floor column x = 1
  Index next = strip + 1;
  for (int y = 0; y < n; ++y) {
    seg.segment_of_point[std::size_t(y * n + 1)] = strip;
    for (int t = 1; t <= 3; ++t) seg.segment_of_point[std::size_t(n * n + y * (n - 1) + t - 1)] = next++;
  }
  seg.segment_size.assign(next, 0);
  for (Index id : seg.segment_of_point) ++seg.segment_size[id];
  s.g_all = build_segment_graph(s.points, s.step1.one_rings, seg, 10);
  REQUIRE(s.g_all.is_large[0]);
  REQUIRE(s.g_all.is_large[1]);
  REQUIRE(s.g_all.is_large[strip]);
  const Index v = s.crease_segment(5);
  const FeatureGraph start = make_graph(s.g_all.representative_point,
                                        {{s.crease_segment(4), v}, {v, s.crease_segment(6)}});
  RefinementParameters parameters;
  parameters.min_crease_angle_degrees = 21.0;
  parameters.two_scale_crease_test = true;
  std::vector<float> angles;
  SECTION("the test decides: the crease vertices stay, with their right angle") {
    parameters.crease_test_decides = true;
    FeatureGraph graph = start;
    refine_vertices(graph, s.points, s.step1, s.g_all, parameters, &angles);
    CHECK(graph.has_vertex(v));
    CHECK(graph.edge_count() == 2);
    REQUIRE(angles.size() > v);
    CHECK(angles[v] == Approx(90).margin(10));
  }
  SECTION("the planes' check as well: the floor's two strips remove them") {
    parameters.crease_test_decides = false;
    FeatureGraph graph = start;
    refine_vertices(graph, s.points, s.step1, s.g_all, parameters, &angles);
    CHECK_FALSE(graph.has_vertex(v));
  }
}

TEST_CASE("refine vertices: bad input throws InvalidInput") {
  const TwoPlanes s = two_planes(6, 90.0);
  FeatureGraph graph(s.g_all.representative_point);
  RefinementParameters parameters;
  parameters.rings = 0;
  CHECK_THROWS_AS(refine_vertices(graph, s.points, s.step1, s.g_all, parameters), InvalidInput);
}

// ---------------------------------------------------------------------------------------
// polish: the items composed

TEST_CASE("polish: a chain along a crease stays one line on the crease") {
  const TwoPlanes s = two_planes(11, 90.0);
  FeatureGraph graph(s.g_all.representative_point);
  for (int y = 0; y + 1 < s.n; ++y) graph.add_edge(s.crease_segment(y), s.crease_segment(y + 1));
  const std::vector<double> spacing = point_spacing(s.points, s.step1.one_rings);
  const std::vector<double> by_segment = segment_spacing(spacing, s.step1.segmentation);
  PolishContext context{s.points, s.step1, s.g_all, spacing, by_segment, 21.0, {}, {}, nullptr};
  PolishParameters parameters;
  parameters.two_scale_crease_test = false;
  PolishReport report;
  const FeatureGraph r = polish(graph, context, parameters, report);
  CHECK(r.vertex_count() == std::size_t(s.n));
  CHECK(r.edge_count() == std::size_t(s.n - 1));
  // On the crease (the y axis) within a quarter of the sample spacing 1.
  for (Index v : r.vertices()) CHECK(std::hypot(r.position(v)[0], r.position(v)[2]) < 0.25);
  SECTION("dropping the border lines without the border is a program error") {
    parameters.drop_border_lines = true;
    CHECK_THROWS_AS(polish(graph, context, parameters, report), std::logic_error);
  }
}

// ---------------------------------------------------------------------------------------
// estimate_noise_level and NormalEstimation::automatic

namespace {

std::vector<Vec3> perpendicular_planes(int n, double h) {
  std::vector<Vec3> points;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) points.push_back(P(i * h, j * h, 0));
  for (int j = 0; j < n; ++j)
    for (int i = 1; i < n; ++i) points.push_back(P(0, j * h, i * h));
  return points;
}

void add_noise(std::vector<Vec3>& points, double sigma, std::uint64_t seed) {
  Random random(seed);
  for (Vec3& p : points)
    for (int i = 0; i < 3; ++i) p[i] += float(sigma * random.gaussian());
}

}  // namespace

TEST_CASE("noise level: exact plane samples give about 0 and noisy ones clearly more") {
  const double h = 0.1;
  std::vector<Vec3> plane;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) plane.push_back(P(i * h, j * h, 0));
  const double clean = estimate_noise_level(plane, k_nearest_neighbors(plane, 15));
  CHECK(clean >= 0.0);
  CHECK(clean < 1e-4);
  std::vector<Vec3> noisy = plane;
  add_noise(noisy, 0.3 * h, 5);
  const double noise = estimate_noise_level(noisy, k_nearest_neighbors(noisy, 15));
  INFO("clean " << clean << ", noisy " << noise);
  CHECK(noise > 0.05);
  SECTION("a list per point is needed") {
    const IndexLists knn = k_nearest_neighbors(plane, 15);
    std::vector<Vec3> fewer(plane.begin(), plane.end() - 1);
    CHECK_THROWS_AS(estimate_noise_level(fewer, knn), InvalidInput);
  }
}

TEST_CASE("noise level: automatic normals pick one_ring_pca when clean and knn_pca when noisy") {
  const double h = 0.1;
  std::vector<Vec3> points = perpendicular_planes(24, h);
  SegmentationParameters parameters;
  parameters.normals = NormalEstimation::automatic;
  const FirstOrderSegmentation clean = segment_point_cloud(points, parameters);
  INFO("clean noise level " << clean.noise_level);
  CHECK(clean.noise_level < parameters.noise_threshold);
  CHECK(clean.normals_used == NormalEstimation::one_ring_pca);
  add_noise(points, 0.3 * h, 11);
  const FirstOrderSegmentation noisy = segment_point_cloud(points, parameters);
  INFO("noisy noise level " << noisy.noise_level);
  CHECK(noisy.noise_level > parameters.noise_threshold);
  CHECK(noisy.normals_used == NormalEstimation::knn_pca);
}
