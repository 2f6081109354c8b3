// Step 6: removal of small components, second pruning, isolated vertices dropped.
#include "featurelines/clean_up.h"
#include "featurelines/errors.h"
#include "graph_fixtures.h"

#include <catch2/catch.hpp>

using namespace featurelines;
using fixtures::concat;
using fixtures::make_graph;
using fixtures::path;
using fixtures::path_range;

TEST_CASE("clean up: a 3-vertex component goes, a 10-vertex loop stays") {
  const auto loop = concat(path_range(0, 9), path({9, 0}));
  const FeatureGraph g = make_graph(20, concat(loop, path({10, 11, 12})), {15});
  const FeatureGraph r = clean_up(g, {5, 5});
  CHECK(r.edges() == fixtures::sorted(loop));
  CHECK(r.vertex_count() == 10);
  CHECK_FALSE(r.has_vertex(11));
  CHECK_FALSE(r.has_vertex(15));  // isolated

  SECTION("a component of exactly min_component_size vertices stays") {
    const FeatureGraph h = make_graph(20, concat(loop, path({10, 11, 12})));
    CHECK(clean_up(h, {3, 5}).vertex_count() == 13);
    CHECK(clean_up(h, {4, 5}).vertex_count() == 10);
  }
}

TEST_CASE("clean up: prunes again and drops the vertices left isolated") {
  // A loop of 10 with a short tail 0-10-11 made by grow and connect.
  const auto loop = concat(path_range(0, 9), path({9, 0}));
  const FeatureGraph g = make_graph(12, concat(loop, path({0, 10, 11})));
  const FeatureGraph r = clean_up(g, {5, 5});
  CHECK(r.edges() == fixtures::sorted(loop));
  CHECK(r.vertex_count() == 10);
  CHECK_FALSE(r.has_vertex(10));
}

TEST_CASE("clean up: bad parameters throw") {
  CHECK_THROWS_AS(clean_up(FeatureGraph(3), {-1, 5}), InvalidInput);
  CHECK_THROWS_AS(clean_up(FeatureGraph(3), {5, 0}), InvalidInput);
  CHECK(clean_up(FeatureGraph(0), {5, 5}).vertex_count() == 0);
}
