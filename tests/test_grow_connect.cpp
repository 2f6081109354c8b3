// Step 5: removal of wrong endings (Algorithm 3) and grow and connect (figure 12 layouts).
#include "featurelines/errors.h"
#include "featurelines/grow_connect.h"
#include "featurelines/prune_branches.h"
#include "featurelines/pruned_mst.h"
#include "graph_fixtures.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <stdexcept>

using namespace featurelines;
using fixtures::concat;
using fixtures::make_graph;
using fixtures::make_segment_graph;
using fixtures::path;
using fixtures::path_range;
using fixtures::placed;

namespace {

/// Line 0..6 along x, then a tail 6-7-8 at the given positions.
std::vector<Vec3> line_with_tail(Vec3 t7, Vec3 t8) {
  std::vector<Vec3> pos;
  for (int i = 0; i <= 6; ++i) pos.push_back(Vec3(float(i), 0, 0));
  pos.push_back(t7);
  pos.push_back(t8);
  return pos;
}

}  // namespace

TEST_CASE("wrong endings: a short tail folding back goes (figure 13)") {
  const auto line = path_range(0, 6);
  const FeatureGraph g = make_graph(9, concat(line, path({6, 7, 8})));
  SECTION("eps = 45 degrees, eta = 143 degrees: removed, vertices kept") {
    const FeatureGraph r = remove_wrong_endings(placed(g, line_with_tail({5, 1, 0}, {4, 1.5f, 0})), 5);
    CHECK(r.edges() == line);
    CHECK(r.vertex_count() == 9);
    CHECK(r.degree(7) == 0);
    CHECK(r.degree(8) == 0);
  }
  SECTION("a right-angled corner (eps = 90 degrees) stays") {
    const FeatureGraph r = remove_wrong_endings(placed(g, line_with_tail({6, 1, 0}, {6, 2, 0})), 5);
    CHECK(r.edges() == g.edges());
  }
  SECTION("a tail that starts back but heads forward (eta < 90 degrees) stays") {
    const FeatureGraph r = remove_wrong_endings(placed(g, line_with_tail({5.5f, 1, 0}, {7, 2, 0})), 5);
    CHECK(r.edges() == g.edges());
  }
  SECTION("a straight line stays") {
    const FeatureGraph r = remove_wrong_endings(placed(g, line_with_tail({7, 0, 0}, {8, 0, 0})), 5);
    CHECK(r.edges() == g.edges());
  }
}

TEST_CASE("wrong endings: a tail of LONG_BRANCH edges is not short") {
  // 6-7-8-9-10-11 folds back along y = 1: five edges.
  std::vector<Vec3> pos;
  for (int i = 0; i <= 6; ++i) pos.push_back(Vec3(float(i), 0, 0));
  for (int i = 5; i >= 1; --i) pos.push_back(Vec3(float(i), 1, 0));
  const FeatureGraph g = make_graph(12, concat(path_range(0, 6), path_range(6, 11)));
  CHECK(remove_wrong_endings(placed(g, pos), 5).edges() == g.edges());
  // With LONG_BRANCH 6 the same tail is short.
  CHECK(remove_wrong_endings(placed(g, pos), 6).edges() == path_range(0, 6));
}

TEST_CASE("wrong endings: two depth-1 edges at a sharp angle lose the longer one") {
  std::vector<Vec3> pos = {{0, 0, 0}, {1, 0, 0}, {2, 2, 0}};
  const FeatureGraph g = make_graph(3, path({1, 0, 2}));
  CHECK(remove_wrong_endings(placed(g, pos), 5).edges() == std::vector<Edge>{{0, 1}});
  SECTION("equal lengths: the edge to the larger index goes") {
    pos[1] = Vec3(5, 0, 0);  // both at distance exactly 5, 53 degrees apart
    pos[2] = Vec3(3, 4, 0);
    CHECK(remove_wrong_endings(placed(g, pos), 5).edges() == std::vector<Edge>{{0, 1}});
  }
  SECTION("a right angle is not sharp") {
    pos[2] = Vec3(0, 2, 0);
    CHECK(remove_wrong_endings(placed(g, pos), 5).edges() == g.edges());
  }
  SECTION("two equal chains at a sharp angle: neither is the tail") {
    const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0.5f, 0}, {2, 1, 0}};
    const FeatureGraph h = make_graph(5, path({2, 1, 0, 3, 4}));
    CHECK(remove_wrong_endings(placed(h, v), 5).edges() == h.edges());
  }
}

TEST_CASE("wrong endings: bad input throws") {
  const FeatureGraph g = make_graph(3, path({0, 1, 2}));
  CHECK_THROWS_AS(remove_wrong_endings(g, 0), InvalidInput);
}

namespace {

/// Figure 12 (a) reduced to one rim: 12 small segments on a unit circle, all between the
/// large segments C = 12 and F = 13; slot 14 is a small segment between C and a large
/// segment X = 15 that is no neighbour of F.
struct Circle {
  SegmentGraph g_all;
  IndexLists large_neighbors;
};

Circle circle() {
  std::vector<Vec3> pos;
  std::vector<Edge> edges;
  for (Index k = 0; k < 12; ++k) {
    const double a = k * M_PI / 6;
    pos.push_back(Vec3(float(std::cos(a)), float(std::sin(a)), 0));
    edges.emplace_back(k, (k + 1) % 12);
    edges.emplace_back(k, 12);
    edges.emplace_back(k, 13);
  }
  pos.push_back(Vec3(0, 0, 1));      // C
  pos.push_back(Vec3(0, 0, -1));     // F
  pos.push_back(Vec3(1, -0.9f, 0));  // 14: straight ahead of endpoint 0 (its edge goes to 1)
  pos.push_back(Vec3(3, 0, 0));      // X
  edges.insert(edges.end(), {{12, 13}, {12, 14}, {14, 15}, {12, 15}});
  Circle c;
  c.g_all = make_segment_graph(pos, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 1},
                               fixtures::sorted(edges));
  c.large_neighbors = find_large_neighbors(c.g_all, 0);
  return c;
}

bool is_single_cycle(const FeatureGraph& g) {
  std::size_t count = 0;
  connected_components(g, &count);
  for (Index v : g.vertices())
    if (g.degree(v) != 2) return false;
  return count == 1 && g.edge_count() == g.vertex_count();
}

}  // namespace

TEST_CASE("grow and connect: a circle with a gap closes (figure 12, case 1)") {
  const Circle c = circle();
  SECTION("gap of three isolated vertices") {
    // 0..8 is a piece; 9, 10, 11 and 14 are isolated.
    const FeatureGraph g = make_graph(16, path_range(0, 8), {9, 10, 11, 14});
    const FeatureGraph r = grow_and_connect(g, c.g_all, c.large_neighbors);
    // 0 grows to 11 and 8 to 9 (the straightest continuations), then 9 and 11 connect;
    // 10 and 14 stay isolated and are removed. 14 shares only C with 0: never grown to.
    CHECK(r.edges() == fixtures::sorted(concat(path_range(0, 9), {{0, 11}, {9, 11}})));
    CHECK(is_single_cycle(r));
    CHECK_FALSE(r.has_vertex(10));
    CHECK_FALSE(r.has_vertex(14));
    // Deterministic.
    CHECK(grow_and_connect(g, c.g_all, c.large_neighbors).edges() == r.edges());
  }
  SECTION("gap of one isolated vertex: every vertex is used") {
    const FeatureGraph g = make_graph(16, path_range(0, 10), {11});
    const FeatureGraph r = grow_and_connect(g, c.g_all, c.large_neighbors);
    CHECK(r.vertex_count() == 12);
    CHECK(is_single_cycle(r));
  }
}

namespace {

/// Cylinder-like rim (figure 12, e_2 and i_2): endpoint 0 between the disc F = 3 and the
/// side segment D = 4; its line goes on to 1 (next to D only); isolated 2 lies between F and
/// the side segment E = 5, and 6 (optional) between F and D.
SegmentGraph cylinder_rim(bool d_touches_e) {
  std::vector<Edge> edges = {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 4}, {2, 3}, {2, 5},
                             {3, 4}, {3, 5}, {3, 6}, {4, 6}};
  if (d_touches_e) edges.emplace_back(4, 5);
  return make_segment_graph(
      {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, -1, 0}, {1, -1, 0}, {0, 1, 0}},
      {0, 0, 0, 1, 1, 1, 0}, fixtures::sorted(edges));
}

}  // namespace

TEST_CASE("grow and connect: growing case 2 on a cylinder-like layout") {
  SECTION("D and E are neighbours: 0 grows to 2") {
    const SegmentGraph g = cylinder_rim(true);
    const FeatureGraph r =
        grow_and_connect(make_graph(7, {{0, 1}}, {2}), g, find_large_neighbors(g, 0));
    CHECK(r.edges() == std::vector<Edge>{{0, 1}, {0, 2}});
  }
  SECTION("D and E are not neighbours: one common large neighbour is not enough") {
    const SegmentGraph g = cylinder_rim(false);
    const FeatureGraph r =
        grow_and_connect(make_graph(7, {{0, 1}}, {2}), g, find_large_neighbors(g, 0));
    CHECK(r.edges() == std::vector<Edge>{{0, 1}});
    CHECK_FALSE(r.has_vertex(2));
  }
  SECTION("case 1 comes before case 2, whatever the angle") {
    // 6 (two common large neighbours, 90 degrees) wins over 2 (case 2, 180 degrees).
    const SegmentGraph g = cylinder_rim(true);
    const FeatureGraph r =
        grow_and_connect(make_graph(7, {{0, 1}}, {2, 6}), g, find_large_neighbors(g, 0));
    CHECK(r.has_edge(0, 6));
    CHECK_FALSE(r.has_edge(0, 2));
  }
}

TEST_CASE("grow and connect: the largest angle at the endpoint wins") {
  // Endpoint 0 with its edge to 1 at (-1,0); isolated 2 at (0,1) (90 degrees), 3 at (1,0.2)
  // (about 169 degrees), 4 at (1,0) (180 degrees); all between large 5 and 6.
  std::vector<Edge> edges;
  for (Index s = 0; s < 5; ++s) edges.insert(edges.end(), {{s, 5}, {s, 6}});
  edges.emplace_back(5, 6);
  const SegmentGraph g = make_segment_graph(
      {{0, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {1, 0.2f, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, -1}},
      {0, 0, 0, 0, 0, 1, 1}, edges);
  const FeatureGraph r =
      grow_and_connect(make_graph(7, {{0, 1}}, {2, 3, 4}), g, find_large_neighbors(g, 0));
  CHECK(r.has_edge(0, 4));
  CHECK(r.degree(0) == 2);
}

namespace {

/// Two pieces 1-0 and 2-3 on the x axis; large 4, 5, 6. `ln` gives the direct large
/// neighbours of 0..3; `extra` more G_all edges among the large segments.
SegmentGraph two_pieces(const std::vector<std::vector<Index>>& ln, std::vector<Edge> extra) {
  std::vector<Edge> edges = {{0, 1}, {2, 3}};
  for (Index s = 0; s < 4; ++s)
    for (Index l : ln[s]) edges.emplace_back(s, l);
  edges.insert(edges.end(), extra.begin(), extra.end());
  return make_segment_graph(
      {{0, 0, 0}, {-1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 0, 1}, {0, 0, -1}, {0, 1, 0}},
      {0, 0, 0, 0, 1, 1, 1}, fixtures::sorted(edges));
}

}  // namespace

TEST_CASE("grow and connect: connecting endpoints") {
  const FeatureGraph pieces = make_graph(7, {{0, 1}, {2, 3}});
  SECTION("case 1: two common large neighbours") {
    const SegmentGraph g = two_pieces({{4, 5}, {4}, {4, 5}, {5}}, {{4, 5}});
    const FeatureGraph r = grow_and_connect(pieces, g, find_large_neighbors(g, 0));
    CHECK(r.edges() == std::vector<Edge>{{0, 1}, {0, 2}, {2, 3}});
  }
  SECTION("case 2: the edge separates 4 from the neighbours 5 and 6") {
    const SegmentGraph g = two_pieces({{4, 5}, {5}, {4, 6}, {6}}, {{5, 6}, {4, 5}, {4, 6}});
    const FeatureGraph r = grow_and_connect(pieces, g, find_large_neighbors(g, 0));
    CHECK(r.edges() == std::vector<Edge>{{0, 1}, {0, 2}, {2, 3}});
  }
  SECTION("no case: 5 and 6 are not neighbours") {
    const SegmentGraph g = two_pieces({{4, 5}, {5}, {4, 6}, {6}}, {{4, 5}, {4, 6}});
    const FeatureGraph r = grow_and_connect(pieces, g, find_large_neighbors(g, 0));
    CHECK(r.edges() == pieces.edges());
  }
  SECTION("the paper's rule makes the long edge 1-3; the length guard refuses it") {
    const SegmentGraph g = two_pieces({{4, 5}, {4, 5}, {4, 5}, {4, 5}}, {{4, 5}});
    const IndexLists ln = find_large_neighbors(g, 0);
    const FeatureGraph r = grow_and_connect(pieces, g, ln);
    CHECK(r.edges() == std::vector<Edge>{{0, 1}, {0, 2}, {1, 3}, {2, 3}});
    // Median input edge length 1: 0-2 (length 2) passes a factor 2.5, 1-3 (4) does not.
    const FeatureGraph guarded = grow_and_connect(pieces, g, ln, 2.5);
    CHECK(guarded.edges() == std::vector<Edge>{{0, 1}, {0, 2}, {2, 3}});
    CHECK(grow_and_connect(pieces, g, ln, 0.0).edges() == r.edges());
  }
}

TEST_CASE("grow and connect: bad input throws") {
  const Circle c = circle();
  CHECK_THROWS_AS(grow_and_connect(FeatureGraph(5), c.g_all, c.large_neighbors), std::logic_error);
  CHECK_THROWS_AS(grow_and_connect(FeatureGraph(16), c.g_all, fixtures::lists({{12}})),
                  InvalidInput);
  CHECK_THROWS_AS(grow_and_connect(FeatureGraph(16), c.g_all, c.large_neighbors, -1.0),
                  InvalidInput);
  CHECK_THROWS_AS(grow_and_connect(FeatureGraph(16), c.g_all, c.large_neighbors, NAN),
                  InvalidInput);
}

TEST_CASE("grow and connect: on a random G_all every new edge meets a case, and runs repeat") {
  // A random layout of 300 segments (a fifth large), steps 3 to 5 run on it twice.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coord(0, 10);
  const Index n = 300;
  std::vector<Vec3> pos;
  std::vector<char> large;
  for (Index i = 0; i < n; ++i) {
    pos.push_back(Vec3(coord(rng), coord(rng), 0));
    large.push_back(rng() % 5 == 0);
  }
  std::vector<Edge> edges;
  for (Index a = 0; a < n; ++a)
    for (Index b = a + 1; b < n; ++b)
      if ((pos[a] - pos[b]).norm() < 1.2f) edges.emplace_back(a, b);
  const SegmentGraph g = make_segment_graph(pos, large, edges);
  const IndexLists ln = find_large_neighbors(g, 1);
  const FeatureGraph before =
      remove_wrong_endings(prune_short_branches(pruned_minimum_spanning_tree(g), 5), 5);
  const FeatureGraph after = grow_and_connect(before, g, ln);
  CHECK(grow_and_connect(before, g, ln).edges() == after.edges());

  auto common = [&](Index a, Index b) {
    std::vector<Index> out;
    std::set_intersection(ln[a].begin(), ln[a].end(), ln[b].begin(), ln[b].end(),
                          std::back_inserter(out));
    return out.size();
  };
  auto case2 = [&](Index a, Index b) {
    // Another large neighbour of a (not shared) touches another of b (not shared).
    auto has = [&](IndexRange r, Index x) { return std::binary_search(r.begin(), r.end(), x); };
    for (Index d : ln[a])
      for (Index e : ln[b])
        if (!has(ln[b], d) && !has(ln[a], e) && has(g.neighbors[d], e)) return true;
    return false;
  };
  std::size_t added = 0;
  for (const Edge& e : after.edges()) {
    if (before.has_edge(e.first, e.second)) continue;
    ++added;
    const std::size_t c = common(e.first, e.second);
    CHECK((c >= 2 || (c == 1 && case2(e.first, e.second))));
  }
  CHECK(added > 0);  // the layout does give the algorithm something to do
  for (const Edge& e : before.edges()) CHECK(after.has_edge(e.first, e.second));
  for (Index v : after.vertices()) CHECK(after.degree(v) > 0);
}
