// Ours (issue 12): no line edge across empty space.
#include "featurelines/empty_space.h"
#include "featurelines/errors.h"

#include <catch2/catch.hpp>

using namespace featurelines;

TEST_CASE("empty space: edges longer than the factor times the local spacing go, the others stay") {
  // Four segments at x = 0, 1, 2 and 12; local spacings 0.5, 0.5, 0.5, 1. A corner slot 4.
  FeatureGraph graph(4);
  const std::vector<Vec3> positions{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(12, 0, 0),
                                    Vec3(2, 3, 0)};
  graph.add_edge(0, 1);
  graph.add_edge(1, 2);
  graph.add_edge(2, 3);  // 10 long: 10 local spacings of its sparser end
  const Index corner = graph.add_slot();
  graph.add_edge(2, corner);  // 3 long: the corner takes its neighbour's spacing, 0.5
  const std::vector<double> spacing{0.5, 0.5, 0.5, 1.0};
  CHECK(remove_long_edges(graph, positions, spacing, 5.0) == 2);
  CHECK(graph.has_edge(0, 1));
  CHECK(graph.has_edge(1, 2));
  CHECK_FALSE(graph.has_edge(2, 3));
  CHECK_FALSE(graph.has_edge(2, corner));
  CHECK(remove_long_edges(graph, positions, spacing, 0.0) == 0);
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
