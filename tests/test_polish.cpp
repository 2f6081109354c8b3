// Step 7 (ours) composed, and its graph items of polish.h: merge_close_vertices,
// break_short_cycles, remove_spikes_at_junctions, slide_junctions_to_corners,
// place_junctions_at_corners and polish().
// close_gaps and refine_vertices have their own files.
#include "featurelines/clean_up.h"
#include "featurelines/empty_space.h"
#include "featurelines/errors.h"
#include "featurelines/polish.h"
#include "featurelines/segment_graph.h"
#include "featurelines/segmentation.h"
#include "graph_fixtures.h"
#include "two_planes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <stdexcept>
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
using fixtures::two_planes;
using fixtures::TwoPlanes;

namespace {


/// Whether the graph (on its present vertices) is connected and has no cycle.
bool is_tree(const FeatureGraph& g) {
  std::size_t count = 0;
  connected_components(g, &count);
  return count == 1 && g.edge_count() + 1 == g.vertex_count();
}

}  // namespace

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
// place_junctions_at_corners

namespace {

// Creases along +x, +y and +z from the origin, sampled at 1, 2, ..., 7; their chains are
// joined at the junction 0, placed at `junction`, through each chain's vertex at 1.
// Vertex 1 + 7 c + i is chain c's vertex at i + 1.
FeatureGraph three_creases(const Vec3& junction, const Vec3& z_offset = Vec3(0, 0, 0)) {
  std::vector<Vec3> positions(22);
  positions[0] = junction;
  put_line(positions, 1, 7, P(1, 0, 0), P(1, 0, 0));
  put_line(positions, 8, 7, P(0, 1, 0), P(0, 1, 0));
  put_line(positions, 15, 7, P(0, 0, 1) + z_offset, P(0, 0, 1));
  return make_graph(positions, concat(concat(path_range(0, 7), path({0, 8})),
                                      concat(path_range(8, 14), concat(path({0, 15}), path_range(15, 21)))));
}

}  // namespace

TEST_CASE("place junctions: a junction along one crease moves into the corner") {
  // The junction sits 1.5 along x; the three creases' lines meet at the origin.
  const FeatureGraph g = three_creases(P(1.5, 0, 0));
  const FeatureGraph r = place_junctions_at_corners(g, 2.5, 0.1);
  CHECK(distance(r.position(0), P(0, 0, 0)) < 1e-5);
  CHECK(r.edges() == g.edges());
  CHECK(same_bits(std::vector<Vec3>(r.positions().begin() + 1, r.positions().end()),
                  std::vector<Vec3>(g.positions().begin() + 1, g.positions().end())));
}

TEST_CASE("place junctions: lines that do not meet, or meet too far, leave the junction") {
  SECTION("the z crease passes 0.5 beside the others' corner") {
    const FeatureGraph g = three_creases(P(1.5, 0, 0), P(0.5, 0.5, 0));
    CHECK(same_bits(place_junctions_at_corners(g, 2.5, 0.1).positions(), g.positions()));
  }
  SECTION("the corner is 3 away, the limit 2.5") {
    const FeatureGraph g = three_creases(P(3, 0, 0));
    CHECK(same_bits(place_junctions_at_corners(g, 2.5, 0.1).positions(), g.positions()));
  }
  SECTION("a shift of 0 moves nothing") {
    const FeatureGraph g = three_creases(P(1.5, 0, 0));
    CHECK(same_bits(place_junctions_at_corners(g, 0, 0.1).positions(), g.positions()));
  }
}

TEST_CASE("place junctions: bent chains give no line; a T's stem fixes the point on its line") {
  SECTION("a bent chain gives no line: the two straight ones place the junction") {
    // The z chain bends away along an arc; its chord line misses the corner by far more
    // than the tolerance, so were it used the lines would not meet and nothing would move.
    FeatureGraph g = three_creases(P(1.5, 0, 0));
    for (int i = 0; i < 7; ++i) {
      const double a = 0.25 * (i + 1);  // along an arc of radius 4 from the origin
      g.set_position(Index(15 + i), P(4 * (1 - std::cos(a)), 0, 4 * std::sin(a)) + P(0, 0.3, 0));
    }
    const FeatureGraph r = place_junctions_at_corners(g, 2.5, 0.1);
    CHECK(distance(r.position(0), P(0, 0, 0)) < 1e-5);
  }
  SECTION("a spur of two vertices past the first gives no line") {
    // A line along x through the junction 0 = origin, and a spur 11-12-13: its two points
    // past the first would make a line meeting the x axis at (-1.94, 0), within reach. The
    // x axis alone fixes no point along it: the junction stays.
    std::vector<Vec3> positions(14);
    put_line(positions, 1, 5, P(1, 0), P(1, 0));
    put_line(positions, 6, 5, P(-1, 0), P(-1, 0));
    positions[11] = P(0, 1);
    positions[12] = P(0.5, 1.9);
    positions[13] = P(1.4, 2.6);
    const FeatureGraph g = make_graph(
        positions, concat(concat(path({0, 1}), path_range(1, 5)),
                          concat(concat(path({0, 6}), path_range(6, 10)), path({0, 11, 12, 13}))));
    CHECK(same_bits(place_junctions_at_corners(g, 2.5, 0.1).positions(), g.positions()));
  }
  SECTION("a stem along y meets the line along x at x = 1: the junction at 0 moves there") {
    // Line -7..7 along x through the junction 0 = (0,0); the stem comes down x = 1.
    std::vector<Vec3> positions(22);
    positions[0] = P(0, 0);
    put_line(positions, 1, 7, P(1, 0), P(1, 0));
    put_line(positions, 8, 7, P(-1, 0), P(-1, 0));
    put_line(positions, 15, 7, P(1, 1), P(0, 1));
    const FeatureGraph g = make_graph(
        positions, concat(concat(path({0, 1}), path_range(1, 7)),
                          concat(concat(path({0, 8}), path_range(8, 14)),
                                 concat(path({0, 15}), path_range(15, 21)))));
    const FeatureGraph r = place_junctions_at_corners(g, 2.5, 0.1);
    CHECK(distance(r.position(0), P(1, 0)) < 1e-5);
  }
}

// ---------------------------------------------------------------------------------------
// join_ends_to_nearby_vertices

namespace {

// A line along x through (-5,0) .. (5,0) (vertices 0-10, 5 at the origin) and a stem along
// y from (0,4) down to (0, stem_end_y) (vertices 11-14, 14 the end).
FeatureGraph line_and_stem(double stem_end_y) {
  std::vector<Vec3> positions(15);
  put_line(positions, 0, 11, P(-5, 0), P(1, 0));
  put_line(positions, 11, 3, P(0, 4), P(0, -1));
  positions[14] = P(0, stem_end_y);
  return make_graph(positions, concat(path_range(0, 10), path_range(11, 14)));
}

std::size_t end_count(const FeatureGraph& g) {
  std::size_t ends = 0;
  for (Index v : g.vertices()) ends += g.degree(v) == 1 ? 1 : 0;
  return ends;
}

}  // namespace

TEST_CASE("join ends: a stem stopping short of a line is joined to it, nothing moves") {
  // The end (0,0.8) lies 0.8 from the line's vertex 5 at the origin, within its own edge's
  // length (1.2 from (0,2)): the end is joined to it.
  const FeatureGraph g = line_and_stem(0.8);
  std::size_t joined = 0;
  const FeatureGraph r = join_ends_to_nearby_vertices(g, 1.0, 12, &joined);
  CHECK(joined == 1);
  CHECK(r.has_edge(14, 5));
  CHECK(r.degree(5) == 3);
  CHECK(end_count(r) == 3);  // the line's two ends and the stem's top
  CHECK(same_bits(r.positions(), g.positions()));
}

TEST_CASE("join ends: a stem that overshot the line is trimmed back to it") {
  // The end (0,-0.4) lies past the line; the origin is nearer to the stem's vertex (0,2)
  // than the end is: the end goes and (0,2) runs on into the origin.
  const FeatureGraph g = line_and_stem(-0.4);
  const FeatureGraph r = join_ends_to_nearby_vertices(g, 1.0, 12);
  CHECK_FALSE(r.has_vertex(14));
  CHECK(r.has_edge(13, 5));
  CHECK(end_count(r) == 3);
}

TEST_CASE("join ends: two ends of a broken line become one line") {
  std::vector<Vec3> positions(10);
  put_line(positions, 0, 5, P(0, 0), P(1, 0));
  put_line(positions, 5, 5, P(4.8, 0.1), P(1, 0));  // 0.81 from end 4
  const FeatureGraph g = make_graph(positions, concat(path_range(0, 4), path_range(5, 9)));
  const FeatureGraph r = join_ends_to_nearby_vertices(g, 1.0, 12);
  // Of the two facing ends, 4 comes first: it is joined to 5, which is no end any more.
  CHECK(r.has_edge(4, 5));
  CHECK(end_count(r) == 2);
  std::size_t components = 0;
  connected_components(r, &components);
  CHECK(components == 1);
}

TEST_CASE("join ends: an end far from other lines, or near its own line only, stays") {
  SECTION("the stem stops 1.5 short, the radius is 1") {
    const FeatureGraph g = line_and_stem(1.5);
    const FeatureGraph r = join_ends_to_nearby_vertices(g, 1.0, 12);
    CHECK(r.edges() == g.edges());
  }
  SECTION("within the radius, but farther than the end's own edge is long") {
    // The end (0,1.5) is 0.5 from its neighbour and 1.5 from the origin: a join would make
    // an edge longer than any the length checks passed there.
    const FeatureGraph g = line_and_stem(1.5);
    const FeatureGraph r = join_ends_to_nearby_vertices(g, 2.0, 12);
    CHECK(r.edges() == g.edges());
  }
  SECTION("min_hops 0 still never joins an end to its own neighbour") {
    // A lone two-vertex line: the only vertex in reach is the end's neighbour.
    const FeatureGraph g = make_graph({P(0, 0), P(0.5, 0)}, path({0, 1}));
    CHECK(join_ends_to_nearby_vertices(g, 1.0, 0).edges() == g.edges());
  }
  SECTION("min_hops 0 does not eat a straight line from its end") {
    // Vertices two edges away are always left out (a join there would only remove the
    // end, making the next vertex an end, and so on along the line).
    std::vector<Vec3> positions(10);
    put_line(positions, 0, 10, P(0, 0), P(1, 0));
    const FeatureGraph g = make_graph(positions, path_range(0, 9));
    CHECK(join_ends_to_nearby_vertices(g, 2.0, 0).edges() == g.edges());
  }
  SECTION("radius 0 joins nothing") {
    const FeatureGraph g = line_and_stem(0.8);
    CHECK(join_ends_to_nearby_vertices(g, 0.0, 12).edges() == g.edges());
  }
  SECTION("a non-finite vertex is no target") {
    // The line's vertex at the origin, 0.8 from the end, is NaN; the others are 1.28 away.
    FeatureGraph g = line_and_stem(0.8);
    g.set_position(5, P(std::nan(""), 0));
    std::size_t joined = 1;
    CHECK(join_ends_to_nearby_vertices(g, 1.0, 12, &joined).edges() == g.edges());
    CHECK(joined == 0);
  }
  SECTION("a vertex that becomes an end by a join is not joined on") {
    // End 0 (0,0.8) on 0-1 is joined to the isolated vertex 2 at the origin, which then
    // ends a line, 0.5 from the middle of the line 6-3-7 at y = -0.5; joins do not chain.
    const std::vector<Vec3> positions = {P(0, 0.8), P(0, 2), P(0, 0),  P(0, -0.5),
                                         P(0, -9),  P(0, -9), P(-1, -0.5), P(1, -0.5)};
    FeatureGraph g = make_graph(positions, concat(path({0, 1}), path({6, 3, 7})), {2});
    std::size_t joined = 0;
    const FeatureGraph r = join_ends_to_nearby_vertices(g, 1.0, 12, &joined);
    CHECK(joined == 1);
    CHECK(r.has_edge(0, 2));
    CHECK(r.degree(2) == 1);
  }
  SECTION("a hook whose end comes back beside its own line: a loop of 8 edges") {
    // 0 (0,0) .. 4 (4,0), up to 5 (4,1), back 6 (3,1.6), 7 (2,1.6), 8 (1,1): end 8 is 1.0
    // from 1, seven edges away along its line (end 0 is 1.41 from 8, beyond the radius).
    std::vector<Vec3> positions = {P(0, 0), P(1, 0), P(2, 0), P(3, 0),   P(4, 0),
                                   P(4, 1), P(3, 1.6), P(2, 1.6), P(1, 1)};
    const FeatureGraph g = make_graph(positions, path_range(0, 8));
    // Closing it would make a cycle of 8 edges, within the short cycles' length.
    CHECK(join_ends_to_nearby_vertices(g, 1.2, 12).edges() == g.edges());
    // With fewer hops excluded it closes: 8 is joined to 1 (within its own edge's 1.17).
    const FeatureGraph r = join_ends_to_nearby_vertices(g, 1.2, 4);
    CHECK(r.has_edge(1, 8));
    CHECK(end_count(r) == 1);  // 0 alone
  }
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
