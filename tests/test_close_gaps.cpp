// Step 7, item 4 (close_gaps.h): line ends joined directly, through a new corner or to the
// middle of a line (a T-junction), within max_gap and max_angle_degrees only; tails lying
// on another line cut back; and median_edge_length, the scale of the gaps.
#include "featurelines/close_gaps.h"
#include "featurelines/errors.h"
#include "graph_fixtures.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

using namespace featurelines;
using fixtures::concat;
using fixtures::make_graph;
using fixtures::P;
using fixtures::distance;
using fixtures::same_bits;
using fixtures::put_line;
using fixtures::path;
using fixtures::path_range;
using fixtures::sorted;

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

TEST_CASE("close gaps: ends facing each other off their directions by more than the limit stay open") {
  // Chain 0..3 on the x axis ends at (3, 0) pointing +x; chain 4..7 runs back from its end
  // 4 = (4, 1.5), pointing -x. The ends are 1.8 apart (within max_gap), each 56 degrees
  // off its own direction from the other: parallel rays, so no corner, no T either.
  std::vector<Vec3> positions(8);
  put_line(positions, 0, 4, P(0, 0), P(1, 0));
  put_line(positions, 4, 4, P(4, 1.5), P(1, 0));
  const FeatureGraph g = make_graph(positions, concat(path_range(0, 3), path_range(4, 7)));
  GapClosingParameters parameters;
  parameters.max_gap = 2.0;
  SECTION("max_angle_degrees 40 (the default): apart") {
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == g.edges());
    CHECK(r.slot_count() == 8);
  }
  SECTION("max_angle_degrees 60: joined directly") {
    parameters.max_angle_degrees = 60.0;
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == sorted(concat(g.edges(), path({3, 4}))));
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

TEST_CASE("close gaps: a tail lying on another line is cut back and its line joins at the corner") {
  // Line 0..16 turns at the corner 12 = origin: up the z axis from (0,0,-12), then along
  // -y to (0,-4,0). Chain 17..22 comes along the x axis from (6,0,0) to (1,0,0), then its
  // tail 23..25 = (0,0,-1.5), (0,0,-2.5), (0,0,-3.5) lies on the first line's edges: the
  // end 25 points along that line, so no join takes it (as near a cube's corner, where a
  // chain's last vertices took the next crease).
  std::vector<Vec3> positions(26);
  put_line(positions, 0, 13, P(0, 0, -12), P(0, 0, 1));
  put_line(positions, 13, 4, P(0, -1, 0), P(0, -1, 0));
  put_line(positions, 17, 6, P(6, 0, 0), P(-1, 0, 0));
  positions[23] = P(0, 0, -1.5);
  positions[24] = P(0, 0, -2.5);
  positions[25] = P(0, 0, -3.5);
  const std::vector<Edge> line = path_range(0, 16), chain = path_range(17, 22);
  const FeatureGraph g = make_graph(positions, concat(line, concat(chain, path({22, 23, 24, 25}))));
  GapClosingParameters parameters;
  parameters.max_gap = 2.0;
  SECTION("doubled_tail_radius 0.5: the tail goes, the chain's new end 22 joins the corner") {
    parameters.doubled_tail_radius = 0.5;
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == sorted(concat(line, concat(chain, path({22, 12})))));
    CHECK_FALSE(r.has_vertex(23));
    CHECK_FALSE(r.has_vertex(24));
    CHECK_FALSE(r.has_vertex(25));
    CHECK(r.degree(12) == 3);
  }
  SECTION("doubled_tail_radius 0: the tail stays, the end open") {
    const FeatureGraph r = close_gaps(g, parameters);
    CHECK(r.edges() == g.edges());
    CHECK(r.degree(25) == 1);
  }
  SECTION("a tail off the other line by more than the radius stays") {
    parameters.doubled_tail_radius = 0.5;
    std::vector<Vec3> off = positions;
    for (Index v : {23, 24, 25}) off[v][0] = 0.8f;
    const FeatureGraph r = close_gaps(make_graph(off, g.edges()), parameters);
    CHECK(r.has_vertex(23));
    CHECK(r.has_vertex(24));
    CHECK(r.has_vertex(25));
  }
  SECTION("near the other line's own end it is no tail: two ends side by side stay") {
    // The first line now ends at the origin (no -y part): the tail lies beside its end.
    parameters.doubled_tail_radius = 0.5;
    const FeatureGraph h =
        make_graph(positions, concat(path_range(0, 12), concat(chain, path({22, 23, 24, 25}))));
    const FeatureGraph r = close_gaps(h, parameters);
    CHECK(r.has_vertex(23));
    CHECK(r.has_vertex(24));
    CHECK(r.has_vertex(25));
  }
}

TEST_CASE("close gaps: an end crossing another line is no tail") {
  // Chain 11..14 comes down x = 0 and ends at 14 = (0, 0.3), within 0.5 of the line 0..10
  // along the x axis but square to it: it is joined (T-junction), not cut.
  std::vector<Vec3> positions(15);
  put_line(positions, 0, 11, P(-5, 0), P(1, 0));
  put_line(positions, 11, 4, P(0, 3.3), P(0, -1));
  const FeatureGraph g = make_graph(positions, concat(path_range(0, 10), path_range(11, 14)));
  GapClosingParameters parameters;
  parameters.max_gap = 2.0;
  parameters.doubled_tail_radius = 0.5;
  const FeatureGraph r = close_gaps(g, parameters);
  CHECK(r.has_vertex(14));
  CHECK(r.edges() == sorted(concat(g.edges(), path({5, 14}))));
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
