// Step 2: G_all and G_large_neighbors on hand-made segmentations and graphs.
#include "featurelines/errors.h"
#include "featurelines/segment_graph.h"
#include "graph_fixtures.h"

#include <catch2/catch.hpp>

#include <random>
#include <set>

using namespace featurelines;
using fixtures::as_vector;

namespace {

struct HandInput {
  std::vector<Vec3> points;
  IndexLists one_rings;
  Segmentation segmentation;
};

// Segment 0: points 0, 1. Segment 1: points 2..5. Segment 2: point 6.
// Point 0 sees point 2 (segments 0-1); only point 6 sees point 1 (segments 0-2, one-way).
HandInput hand_input() {
  HandInput in;
  in.points = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 4, 0}, {0, 6, 0}, {0, 8, 0}, {10, 0, 0}};
  in.one_rings = fixtures::lists({{1, 2}, {0}, {3}, {2, 4}, {3, 5}, {4}, {1}});
  in.segmentation.segment_of_point = {0, 0, 1, 1, 1, 1, 2};
  in.segmentation.segment_size = {2, 4, 1};
  return in;
}

}  // namespace

TEST_CASE("G_all: representative points, sizes and edges of a hand segmentation") {
  const HandInput in = hand_input();
  const SegmentGraph g = build_segment_graph(in.points, in.one_rings, in.segmentation, 0);
  REQUIRE(g.vertex_count() == 3);
  CHECK(g.size == std::vector<Index>{2, 4, 1});
  CHECK(g.representative_point[0] == Vec3(1, 0, 0));
  CHECK(g.representative_point[1] == Vec3(0, 5, 0));
  CHECK(g.representative_point[2] == Vec3(10, 0, 0));
  CHECK(g.edge_count() == 2);
  CHECK(as_vector(g.neighbors[0]) == std::vector<Index>{1, 2});
  CHECK(as_vector(g.neighbors[1]) == std::vector<Index>{0});
  CHECK(as_vector(g.neighbors[2]) == std::vector<Index>{0});
  // Mean size 7/3: only segment 1 (4 points) is large; the threshold is ceil(7/3).
  CHECK(g.large_segment_size == 3);
  CHECK(g.is_large == std::vector<char>{0, 1, 0});

  SECTION("a user threshold replaces the mean") {
    const SegmentGraph h = build_segment_graph(in.points, in.one_rings, in.segmentation, 2);
    CHECK(h.large_segment_size == 2);
    CHECK(h.is_large == std::vector<char>{1, 1, 0});
  }
}

TEST_CASE("G_all: the threshold is the mean segment size, inclusive") {
  // Sizes 1, 1, 1, 1, 6: mean 2. A segment of exactly the mean size is large.
  HandInput in;
  for (int i = 0; i < 10; ++i) in.points.push_back(Vec3(float(i), 0, 0));
  in.one_rings = fixtures::lists(std::vector<std::vector<Index>>(10));
  in.segmentation.segment_of_point = {0, 1, 2, 3, 4, 4, 4, 4, 4, 4};
  in.segmentation.segment_size = {1, 1, 1, 1, 6};
  SegmentGraph g = build_segment_graph(in.points, in.one_rings, in.segmentation, 0);
  CHECK(g.large_segment_size == 2);
  CHECK(g.is_large == std::vector<char>{0, 0, 0, 0, 1});
  CHECK(g.edge_count() == 0);

  in.segmentation.segment_of_point = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4};
  in.segmentation.segment_size = {2, 2, 2, 2, 2};
  g = build_segment_graph(in.points, in.one_rings, in.segmentation, 0);
  CHECK(g.large_segment_size == 2);
  CHECK(g.is_large == std::vector<char>(5, 1));
}

TEST_CASE("G_all: edges match a direct set computation on random input") {
  std::mt19937 rng(7);
  const Index n = 400, segments = 37;
  HandInput in;
  std::uniform_int_distribution<Index> point(0, n - 1), segment(0, segments - 1);
  std::uniform_real_distribution<float> coord(-1, 1);
  in.segmentation.segment_size.assign(segments, 0);
  for (Index i = 0; i < n; ++i) {
    in.points.push_back(Vec3(coord(rng), coord(rng), coord(rng)));
    // Every segment gets at least one point.
    const Index s = i < segments ? i : segment(rng);
    in.segmentation.segment_of_point.push_back(s);
    ++in.segmentation.segment_size[s];
  }
  std::set<std::pair<Index, Index>> expected;
  for (Index i = 0; i < n; ++i) {
    std::set<Index> ring;
    while (ring.size() < 6) {
      const Index j = point(rng);
      if (j != i) ring.insert(j);
    }
    in.one_rings.append(ring.begin(), ring.end());
    for (Index j : ring) {
      const Index a = in.segmentation.segment_of_point[i];
      const Index b = in.segmentation.segment_of_point[j];
      if (a != b) expected.insert({std::min(a, b), std::max(a, b)});
    }
  }
  const SegmentGraph g = build_segment_graph(in.points, in.one_rings, in.segmentation, 0);
  std::set<std::pair<Index, Index>> got;
  for (Index a = 0; a < segments; ++a) {
    const auto list = as_vector(g.neighbors[a]);
    CHECK(std::is_sorted(list.begin(), list.end()));
    for (Index b : list) {
      const auto back = as_vector(g.neighbors[b]);
      CHECK(std::binary_search(back.begin(), back.end(), a));
      got.insert({std::min(a, b), std::max(a, b)});
    }
  }
  CHECK(got == expected);
  CHECK(g.edge_count() == expected.size());
  // Means, checked against a direct sum.
  for (Index s = 0; s < segments; ++s) {
    Vec3 sum(0, 0, 0);
    for (Index i = 0; i < n; ++i)
      if (in.segmentation.segment_of_point[i] == s) sum += in.points[i];
    sum /= float(in.segmentation.segment_size[s]);
    CHECK((g.representative_point[s] - sum).norm() < 1e-5f);
  }
}

TEST_CASE("G_all: inconsistent input throws InvalidInput") {
  HandInput in = hand_input();
  SECTION("empty cloud") {
    CHECK_THROWS_AS(build_segment_graph({}, IndexLists{}, Segmentation{}, 0), InvalidInput);
  }
  SECTION("label count differs from point count") {
    in.segmentation.segment_of_point.pop_back();
    CHECK_THROWS_AS(build_segment_graph(in.points, in.one_rings, in.segmentation, 0),
                    InvalidInput);
  }
  SECTION("one-ring count differs from point count") {
    in.points.push_back(Vec3(0, 0, 0));
    in.segmentation.segment_of_point.push_back(2);
    in.segmentation.segment_size[2] = 2;
    CHECK_THROWS_AS(build_segment_graph(in.points, in.one_rings, in.segmentation, 0),
                    InvalidInput);
  }
  SECTION("label out of range") {
    in.segmentation.segment_of_point[6] = 3;
    CHECK_THROWS_AS(build_segment_graph(in.points, in.one_rings, in.segmentation, 0),
                    InvalidInput);
  }
  SECTION("sizes that are not the label counts") {
    in.segmentation.segment_size[1] = 5;
    CHECK_THROWS_AS(build_segment_graph(in.points, in.one_rings, in.segmentation, 0),
                    InvalidInput);
  }
  SECTION("1-ring entry out of range") {
    in.one_rings.items[0] = 70;
    CHECK_THROWS_AS(build_segment_graph(in.points, in.one_rings, in.segmentation, 0),
                    InvalidInput);
  }
  SECTION("negative threshold") {
    CHECK_THROWS_AS(build_segment_graph(in.points, in.one_rings, in.segmentation, -1),
                    InvalidInput);
  }
}

TEST_CASE("G_large_neighbors: figure 14, searching through small segments") {
  // Large n1 = 0, n2 = 1. Small: s = 2 touches only small a = 3 and b = 4; a touches n1,
  // b touches n2. i1 = 5 lies between n1 and n2; i2 = 6 lies inside n1.
  const std::vector<Vec3> pos(7, Vec3(0, 0, 0));
  const SegmentGraph g = fixtures::make_segment_graph(
      pos, {1, 1, 0, 0, 0, 0, 0},
      {{2, 3}, {2, 4}, {3, 4}, {0, 3}, {1, 4}, {0, 5}, {1, 5}, {0, 6}, {0, 1}});
  const IndexLists ln = find_large_neighbors(g, 2);
  REQUIRE(ln.size() == 7);
  CHECK(ln[0].empty());
  CHECK(ln[1].empty());
  CHECK(as_vector(ln[2]) == std::vector<Index>{0, 1});
  CHECK(as_vector(ln[5]) == std::vector<Index>{0, 1});
  CHECK(as_vector(ln[6]) == std::vector<Index>{0});

  SECTION("depth 0: only direct large neighbours") {
    const IndexLists d0 = find_large_neighbors(g, 0);
    CHECK(d0[2].empty());
    CHECK(as_vector(d0[3]) == std::vector<Index>{0});
    CHECK(as_vector(d0[6]) == std::vector<Index>{0});
  }
  SECTION("depth 1 reaches the neighbours of s's small neighbours") {
    CHECK(as_vector(find_large_neighbors(g, 1)[2]) == std::vector<Index>{0, 1});
  }
}

TEST_CASE("G_large_neighbors: depth counts small steps and never crosses a large segment") {
  // s = 0 - 1 - 2 - 3 - L = 4 (a chain of small segments), and s - L2 = 5 - t = 6 - L3 = 7.
  const std::vector<Vec3> pos(8, Vec3(0, 0, 0));
  const SegmentGraph g = fixtures::make_segment_graph(
      pos, {0, 0, 0, 0, 1, 1, 0, 1}, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 5}, {5, 6}, {6, 7}});
  CHECK(as_vector(find_large_neighbors(g, 2)[0]) == std::vector<Index>{5});
  CHECK(as_vector(find_large_neighbors(g, 3)[0]) == std::vector<Index>{4, 5});
  CHECK(as_vector(find_large_neighbors(g, 10)[0]) == std::vector<Index>{4, 5});
  CHECK(as_vector(find_large_neighbors(g, 10)[6]) == std::vector<Index>{5, 7});
  CHECK_THROWS_AS(find_large_neighbors(g, -1), InvalidInput);
}

TEST_CASE("G_large_neighbors: an inconsistent G_all throws") {
  SegmentGraph g = fixtures::make_segment_graph(std::vector<Vec3>(3, Vec3(0, 0, 0)),
                                                {1, 0, 0}, {{0, 1}, {1, 2}});
  SECTION("asymmetric lists") {
    g.neighbors = fixtures::lists({{1}, {0, 2}, {}});
    CHECK_THROWS_AS(find_large_neighbors(g, 1), InvalidInput);
  }
  SECTION("array lengths differ") {
    g.is_large.pop_back();
    CHECK_THROWS_AS(find_large_neighbors(g, 1), InvalidInput);
  }
  SECTION("a neighbour out of range") {
    g.neighbors = fixtures::lists({{1}, {0, 9}, {1}});
    CHECK_THROWS_AS(find_large_neighbors(g, 1), InvalidInput);
  }
}

TEST_CASE("automatic large segment size: the paper's mean, capped where there is no small segment") {
  Segmentation many_small;  // 2 faces of 1000 and 100 segments of 2: mean 12
  many_small.segment_size = {1000, 1000};
  many_small.segment_size.resize(102, 2);
  many_small.segment_of_point.resize(2200);
  CHECK(automatic_large_segment_size(many_small) == mean_segment_size(many_small));
  Segmentation faces_only;  // 6 faces of about 1000: the mean would make half of them small
  faces_only.segment_size = {990, 1000, 1005, 1010, 995, 1000};
  faces_only.segment_of_point.resize(6000);
  CHECK(mean_segment_size(faces_only) == 1000);
  CHECK(automatic_large_segment_size(faces_only) <= 990);  // every face is large
  // Very noisy normals: most points are one-point segments, the median point's too. The
  // paper's threshold (2: the one-point segments are candidates) stays; a cap of 1 would
  // make every segment large and give no line at all.
  Segmentation noisy;
  noisy.segment_size.assign(1500, 1);
  noisy.segment_size.resize(1600, 5);
  noisy.segment_of_point.resize(2000);
  CHECK(mean_segment_size(noisy) == 2);
  CHECK(automatic_large_segment_size(noisy) == 2);
  // Outliers' one-point segments count neither in the mean nor in the median.
  Segmentation with_outliers = many_small;
  with_outliers.segment_size.resize(102 + 50, 1);
  with_outliers.segment_of_point.resize(2250);
  CHECK(automatic_large_segment_size(with_outliers, 50) == automatic_large_segment_size(many_small));
}
