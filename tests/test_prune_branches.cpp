// Step 4: branch depth and Algorithm 2 on hand-made graphs (figures 10 and 11).
#include "featurelines/errors.h"
#include "featurelines/prune_branches.h"
#include "graph_fixtures.h"

#include <catch2/catch.hpp>

#include <numeric>
#include <random>
#include <stdexcept>

using namespace featurelines;
using fixtures::concat;
using fixtures::make_graph;
using fixtures::path;
using fixtures::path_range;

TEST_CASE("branch depth: longest simple path away from the start") {
  // 0-1-2-3 with a fork 1-4-5-6 and a cycle 2-7-8-2.
  const FeatureGraph g =
      make_graph(9, concat(concat(path_range(0, 3), path({1, 4, 5, 6})), path({2, 7, 8, 2})));
  CHECK(branch_depth(g, 0, 1, 100) == 4);  // 0-1-2-7-8 (through the cycle) or 0-1-4-5-6
  CHECK(branch_depth(g, 1, 0, 100) == 1);
  CHECK(branch_depth(g, 1, 4, 100) == 3);
  CHECK(branch_depth(g, 1, 2, 100) == 3);  // 1-2-7-8 or 1-2-8-7: the cycle is walked once
  CHECK(branch_depth(g, 2, 7, 100) == 2);  // 2-7-8, never back through 2
  CHECK(branch_depth(g, 0, 1, 2) == 2);    // capped
  CHECK_THROWS_AS(branch_depth(g, 0, 2, 5), std::logic_error);  // not an edge
  CHECK_THROWS_AS(branch_depth(g, 0, 1, 0), InvalidInput);
}

TEST_CASE("prune branches: short side branches of a long line go (figures 10 and 11)") {
  // A line 0..14; side branch 6-20-21 (depth 2) and 9-30 (depth 1).
  const FeatureGraph g =
      make_graph(31, concat(path_range(0, 14), concat(path({6, 20, 21}), path({9, 30}))));
  const FeatureGraph p = prune_short_branches(g, 5);
  CHECK(p.edges() == path_range(0, 14));
  // The vertices stay, isolated, for the grow step.
  CHECK(p.vertex_count() == g.vertex_count());
  for (Index v : {20u, 21u, 30u}) {
    CHECK(p.has_vertex(v));
    CHECK(p.degree(v) == 0);
  }
}

TEST_CASE("prune branches: one long branch and several short ones keep the deepest short") {
  // 0 has a long branch 0-1-..-6 and short ones 0-10-11-12 (3), 0-20-21 (2), 0-30 (1).
  const auto long_branch = path_range(0, 6);
  const auto deepest = path({0, 10, 11, 12});
  const FeatureGraph g =
      make_graph(31, concat(concat(long_branch, deepest), concat(path({0, 20, 21}), path({0, 30}))));
  const FeatureGraph p = prune_short_branches(g, 5);
  CHECK(p.edges() == fixtures::sorted(concat(long_branch, deepest)));
  CHECK(p.vertex_count() == g.vertex_count());

  SECTION("a tie between the deepest short branches keeps the smaller neighbour") {
    const FeatureGraph h = make_graph(
        31, concat(concat(long_branch, path({0, 20, 21})), concat(path({0, 10, 11}), path({0, 30}))));
    CHECK(prune_short_branches(h, 5).edges() ==
          fixtures::sorted(concat(long_branch, path({0, 10, 11}))));
  }
}

TEST_CASE("prune branches: what Algorithm 2 leaves alone") {
  SECTION("a star of short branches (no long one)") {
    const FeatureGraph g = make_graph(7, concat(path({0, 1, 2}), concat(path({0, 3, 4}), path({0, 5}))));
    CHECK(prune_short_branches(g, 5).edges() == g.edges());
  }
  SECTION("three long branches") {
    // Nothing short: unchanged.
    const FeatureGraph g = make_graph(20, concat(concat(path_range(0, 6), path({0, 10, 11, 12, 13, 14})),
                                                 path({0, 15, 16, 17, 18, 19})));
    CHECK(prune_short_branches(g, 5).edges() == g.edges());
  }
  SECTION("degree-2 vertices are never treated") {
    const FeatureGraph g = make_graph(3, path({0, 1, 2}));
    CHECK(prune_short_branches(g, 5).edges() == g.edges());
  }
}

TEST_CASE("prune branches: graphs with cycles (after grow and connect)") {
  SECTION("a short tail on a long loop goes, the loop stays") {
    // Loop 0..9, tail 0-10-11.
    auto loop = concat(path_range(0, 9), path({9, 0}));
    const FeatureGraph g = make_graph(12, concat(loop, path({0, 10, 11})));
    const FeatureGraph p = prune_short_branches(g, 5);
    CHECK(p.edges() == fixtures::sorted(loop));
    CHECK(p.degree(10) == 0);
  }
  SECTION("a small cycle at a junction is cut, not deleted with the kept line") {
    // 0 on two long lines (0-1..5, 0-10..14) and a triangle 0-20-21-0: both triangle
    // branches are short and reach each other; they go, the lines stay.
    const auto lines = concat(path_range(0, 5), path({0, 10, 11, 12, 13, 14}));
    const FeatureGraph g = make_graph(22, concat(lines, path({0, 20, 21, 0})));
    const FeatureGraph p = prune_short_branches(g, 5);
    CHECK(p.edges() == fixtures::sorted(lines));
  }
  SECTION("a dense cluster terminates") {
    FeatureGraph g(12);
    for (Index a = 0; a < 12; ++a)
      for (Index b = a + 1; b < 12; ++b) g.add_edge(a, b);
    const FeatureGraph p = prune_short_branches(g, 5);
    CHECK(p.vertex_count() == 12);
  }
  CHECK_THROWS_AS(prune_short_branches(FeatureGraph(3), 0), InvalidInput);
}

TEST_CASE("prune branches: the result does not depend on the vertex numbering of a tree") {
  const auto edges = concat(concat(path_range(0, 14), path({6, 20, 21})),
                            concat(path({9, 30}), path({3, 40, 41})));
  const FeatureGraph reference = prune_short_branches(make_graph(43, edges), 5);
  std::mt19937 rng(3);
  std::vector<Index> relabel(43);
  std::iota(relabel.begin(), relabel.end(), 0);
  for (int trial = 0; trial < 10; ++trial) {
    std::shuffle(relabel.begin(), relabel.end(), rng);
    std::vector<Edge> mapped;
    for (const Edge& e : edges) mapped.emplace_back(relabel[e.first], relabel[e.second]);
    const FeatureGraph p = prune_short_branches(make_graph(43, fixtures::sorted(mapped)), 5);
    std::vector<Edge> expected;
    for (const Edge& e : reference.edges()) expected.emplace_back(relabel[e.first], relabel[e.second]);
    CHECK(p.edges() == fixtures::sorted(expected));
  }
}
