// The feature graph container and its connected components.
#include "featurelines/errors.h"
#include "featurelines/feature_graph.h"
#include "graph_fixtures.h"

#include <catch2/catch.hpp>

#include <limits>
#include <stdexcept>

using namespace featurelines;
using fixtures::make_graph;

TEST_CASE("feature graph: edges, vertices and counts") {
  FeatureGraph g(6);
  REQUIRE(g.slot_count() == 6);
  REQUIRE(g.vertex_count() == 0);
  g.add_edge(4, 1);
  g.add_edge(1, 0);
  g.add_edge(1, 3);
  g.add_edge(3, 1);  // already there
  g.add_vertex(5);
  CHECK(g.vertex_count() == 5);
  CHECK(g.edge_count() == 3);
  CHECK(g.neighbors(1) == std::vector<Index>{0, 3, 4});
  CHECK(g.has_edge(3, 1));
  CHECK_FALSE(g.has_edge(0, 4));
  CHECK_FALSE(g.has_vertex(2));
  CHECK(g.vertices() == std::vector<Index>{0, 1, 3, 4, 5});
  CHECK(g.edges() == std::vector<Edge>{{0, 1}, {1, 3}, {1, 4}});

  SECTION("removing an edge keeps the vertices") {
    g.remove_edge(1, 4);
    g.remove_edge(1, 4);  // absent: nothing happens
    CHECK(g.edge_count() == 2);
    CHECK(g.has_vertex(4));
    CHECK(g.degree(4) == 0);
  }
  SECTION("removing a vertex removes its edges") {
    g.remove_vertex(1);
    CHECK(g.vertex_count() == 4);
    CHECK(g.edge_count() == 0);
    CHECK(g.degree(0) == 0);
    CHECK(g.vertices() == std::vector<Index>{0, 3, 4, 5});
  }
}

TEST_CASE("feature graph: every slot has its position") {
  FeatureGraph g({Vec3(1, 0, 0), Vec3(2, 0, 0)});
  CHECK(g.slot_count() == 2);
  CHECK(g.vertex_count() == 0);
  CHECK(g.position(1) == Vec3(2, 0, 0));
  const Index v = g.add_slot(Vec3(0, 3, 0));
  CHECK(v == 2);
  CHECK(g.has_vertex(v));
  g.set_position(0, Vec3(0, 0, 4));
  CHECK(g.positions() == std::vector<Vec3>{Vec3(0, 0, 4), Vec3(2, 0, 0), Vec3(0, 3, 0)});
  // Removing a vertex keeps its slot's position.
  g.add_edge(0, 2);
  g.remove_vertex(0);
  CHECK(g.position(0) == Vec3(0, 0, 4));
  CHECK(FeatureGraph(2).positions() == std::vector<Vec3>(2, Vec3(0, 0, 0)));
}

TEST_CASE("feature graph: bad indices and loops are program errors") {
  FeatureGraph g(3);
  // std::logic_error, not InvalidInput (whose message is meant for the user).
  auto program_error = [](auto&& misuse) {
    try {
      misuse();
    } catch (const InvalidInput&) {
      return false;
    } catch (const std::logic_error&) {
      return true;
    }
    return false;
  };
  CHECK(program_error([&] { g.add_vertex(3); }));
  CHECK(program_error([&] { g.add_edge(0, 7); }));
  CHECK(program_error([&] { g.add_edge(2, 2); }));
  CHECK(program_error([&] { g.remove_vertex(9); }));
  CHECK(program_error([&] { g.set_position(3, Vec3(0, 0, 0)); }));
  CHECK(g.edge_count() == 0);
  CHECK(g.vertex_count() == 0);
}

TEST_CASE("feature graph: components numbered by their smallest vertex") {
  // {5, 6, 2}, {0, 4}, {3} isolated; slot 1 absent.
  FeatureGraph g = make_graph(7, {{5, 6}, {2, 6}, {0, 4}}, {3});
  std::size_t count = 0;
  const std::vector<Index> c = connected_components(g, &count);
  const Index none = std::numeric_limits<Index>::max();
  CHECK(count == 3);
  CHECK(c == std::vector<Index>{0, none, 1, 2, 0, 1, 1});
  CHECK(connected_components(FeatureGraph(0), &count).empty());
  CHECK(count == 0);
}
