// Ours (issue 12): no line edge across empty space.
#include "featurelines/empty_space.h"
#include "featurelines/errors.h"

#include <catch2/catch.hpp>

using namespace featurelines;

namespace {

// Two rows of points 0.1 apart along x, at y = 0: from x = 0 to 1 and from x = 3 to 4
// (a gap of 2, 20 spacings), each point's spacing 0.1.
std::vector<Vec3> two_rows() {
  std::vector<Vec3> points;
  for (int i = 0; i <= 10; ++i) points.emplace_back(0.1f * float(i), 0.0f, 0.0f);
  for (int i = 0; i <= 10; ++i) points.emplace_back(3.0f + 0.1f * float(i), 0.0f, 0.0f);
  return points;
}

}  // namespace

TEST_CASE("empty space: a long edge across the gap goes, a long edge over the points is split") {
  const std::vector<Vec3> points = two_rows();
  const std::vector<double> point_spacing(points.size(), 0.1);
  // Segments 0..3 at x = 0, 1, 3, 4 (local spacing 0.1 each), a corner slot 4 at x = 0.1.
  FeatureGraph graph({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(4, 0, 0)});
  const std::vector<double> segment_spacing{0.1, 0.1, 0.1, 0.1};
  graph.add_edge(0, 1);  // 1 long over the first row: 20 local spacings (half the 1-ring's)
  graph.add_edge(1, 2);  // 2 long across the gap
  graph.add_edge(2, 3);  // over the second row
  const Index corner = graph.add_slot(Vec3(0.1f, 0, 0));
  graph.add_edge(0, corner);  // short: kept as it is

  LongEdgeParameters cut_only;
  FeatureGraph cut = graph;
  CHECK(cut_edges_across_empty_space(cut, points, point_spacing, segment_spacing, cut_only) ==
        1);
  CHECK(cut.has_edge(0, 1));
  CHECK_FALSE(cut.has_edge(1, 2));
  CHECK(cut.has_edge(2, 3));
  CHECK(cut.has_edge(0, corner));
  CHECK(cut.positions() == graph.positions());

  LongEdgeParameters split = cut_only;
  split.split_sampled = true;
  CHECK(cut_edges_across_empty_space(graph, points, point_spacing, segment_spacing, split) == 1);
  CHECK_FALSE(graph.has_edge(1, 2));
  CHECK_FALSE(graph.has_edge(0, 1));
  // Pieces of at most 4 x 0.05 = 0.2: five per row, four new vertices each, on the row.
  CHECK(graph.vertex_count() == 5 + 8);
  CHECK(graph.edge_count() == 5 + 5 + 1);
  for (const Edge& e : graph.edges()) {
    CHECK((graph.position(e.first) - graph.position(e.second)).norm() <= 0.2f + 1e-5f);
    CHECK(graph.position(e.first)[1] == 0.0f);
  }
  // Beyond remove_beyond 1-ring spacings of the coarser end an edge goes even over the
  // points: 0-1 and 2-3 are 10 spacings long.
  FeatureGraph beyond = cut;
  LongEdgeParameters strict = split;
  strict.remove_beyond = 5;
  CHECK(cut_edges_across_empty_space(beyond, points, point_spacing, segment_spacing, strict) ==
        2);
  CHECK(beyond.edge_count() == 1);
  CHECK(beyond.has_edge(0, corner));
  // Factor 0 keeps every edge.
  LongEdgeParameters off;
  off.factor = 0;
  FeatureGraph kept = cut;
  CHECK(cut_edges_across_empty_space(kept, points, point_spacing, segment_spacing, off) == 0);
  CHECK(kept.edge_count() == cut.edge_count());
}

TEST_CASE("empty space: the spacing of a segment is its points' mean 1-ring distance") {
  const std::vector<Vec3> points{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(9, 9, 9)};
  IndexLists rings;
  const std::vector<Index> r0{1}, r1{0, 2}, r2{1}, r3{};
  rings.append(r0.begin(), r0.end());
  rings.append(r1.begin(), r1.end());
  rings.append(r2.begin(), r2.end());
  rings.append(r3.begin(), r3.end());
  Segmentation seg;
  seg.segment_of_point = {0, 0, 1, 2};
  seg.segment_size = {2, 1, 1};
  const std::vector<double> s = segment_spacing(points, rings, seg);
  REQUIRE(s.size() == 3);
  CHECK(s[0] == Approx((1.0 + 1.5) / 2));
  CHECK(s[1] == Approx(2.0));
  CHECK(s[2] == 0.0);  // an outlier: no 1-ring
  seg.segment_of_point.pop_back();
  CHECK_THROWS_AS(segment_spacing(points, rings, seg), InvalidInput);
}

TEST_CASE("empty space: a corner of close_gaps off the data loses its edges, however short") {
  // Where two rays meet outside the scanned region (an occlusion silhouette), the corner
  // close_gaps made lies off the data: its edges are short, but they run over empty space.
  const std::vector<Vec3> points = two_rows();
  const std::vector<double> point_spacing(points.size(), 0.1);
  FeatureGraph graph({Vec3(0.5f, 0, 0), Vec3(0.7f, 0, 0)});
  // The segments' 1-ring spacing is coarser than the points' (as along scan lines), so an
  // edge is long beyond 4 x 0.1.
  const std::vector<double> segment_spacing{0.2, 0.2};
  // 0.25 above the first row (2.5 spacings): no point within twice its spacing.
  const Index off = graph.add_slot(Vec3(0.6f, 0.25f, 0));
  // 0.05 above it: on the data.
  const Index on = graph.add_slot(Vec3(0.6f, 0.05f, 0));
  graph.add_edge(0, off);
  graph.add_edge(off, 1);
  graph.add_edge(0, on);
  graph.add_edge(on, 1);
  LongEdgeParameters parameters;  // factor 4: every edge here is shorter than 4 x 0.1
  parameters.split_sampled = true;
  CHECK(cut_edges_across_empty_space(graph, points, point_spacing, segment_spacing,
                                     parameters) == 2);
  CHECK_FALSE(graph.has_edge(0, off));
  CHECK_FALSE(graph.has_edge(off, 1));
  CHECK(graph.has_edge(0, on));
  CHECK(graph.has_edge(on, 1));
  CHECK(graph.slot_count() == 4);  // short edges are never split
  // Between two segments the same short edge is never probed: their ends are on the data.
  FeatureGraph segments({Vec3(0.5f, 0, 0), Vec3(0.6f, 0.25f, 0)});
  segments.add_edge(0, 1);
  CHECK(cut_edges_across_empty_space(segments, points, point_spacing, segment_spacing,
                                     parameters) == 0);
}

TEST_CASE("empty space: a corner of close_gaps is a point of the surface, an edge may cross a gap") {
  // The probes along an edge accept a point within twice its spacing (a line crossing a
  // gap between scan stripes), the corner itself only within 1.75 spacings.
  const std::vector<Vec3> points = two_rows();
  const std::vector<double> point_spacing(points.size(), 0.1);
  const std::vector<double> segment_spacing{0.2, 0.2};
  LongEdgeParameters parameters;
  for (const float height : {0.15f, 0.19f}) {
    INFO("corner " << height << " above the row");
    FeatureGraph graph({Vec3(0.5f, 0, 0), Vec3(0.7f, 0, 0)});
    const Index corner = graph.add_slot(Vec3(0.6f, height, 0));
    graph.add_edge(0, corner);
    graph.add_edge(corner, 1);
    const bool off = height > 0.175f;
    CHECK(cut_edges_across_empty_space(graph, points, point_spacing, segment_spacing,
                                       parameters) == (off ? 2u : 0u));
    CHECK(graph.has_edge(0, corner) == !off);
  }
  // With the tolerance of the probes (2) the corner 1.9 spacings off stays.
  parameters.corner_within_spacings = 2;
  FeatureGraph graph({Vec3(0.5f, 0, 0), Vec3(0.7f, 0, 0)});
  const Index corner = graph.add_slot(Vec3(0.6f, 0.19f, 0));
  graph.add_edge(0, corner);
  graph.add_edge(corner, 1);
  CHECK(cut_edges_across_empty_space(graph, points, point_spacing, segment_spacing,
                                     parameters) == 0);
}
