// Step 7 (refine_vertices.h): line vertices moved onto the crease where the two nearest
// planes meet, and removed where the crease is shallower than asked.
#include "featurelines/errors.h"
#include "featurelines/feature_graph.h"
#include "featurelines/refine_vertices.h"
#include "graph_fixtures.h"
#include "two_planes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

using namespace featurelines;
using fixtures::make_graph;
using fixtures::P;
using fixtures::distance;
using fixtures::same_bits;
using fixtures::two_planes;
using fixtures::TwoPlanes;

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
