// Face loops: the closed cycles of the line graph that bound the part's surface patches, on
// exact line graphs of a cube and a stepped block and on the lines the pipeline finds.
#include "featurelines/pipeline.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

using namespace featurelines;

namespace {

/// The line mesh of a polyhedron's edges, each edge cut into `pieces` (so the loops run
/// through degree-2 vertices too). Corners are shared.
LineMesh polyhedron_lines(const std::vector<Vec3>& corners, const std::vector<Edge>& edges,
                          int pieces) {
  LineMesh mesh;
  std::vector<LineMesh::VertexHandle> corner;
  for (const Vec3& p : corners) corner.push_back(mesh.add_vertex(p));
  for (const Edge& e : edges) {
    auto previous = corner[e.first];
    for (int i = 1; i <= pieces; ++i) {
      const auto next =
          i == pieces ? corner[e.second]
                      : mesh.add_vertex(corners[e.first] +
                                        (corners[e.second] - corners[e.first]) * (float(i) / pieces));
      mesh.new_edge(previous, next);
      previous = next;
    }
  }
  return mesh;
}

LineMesh cube_lines(int pieces) {
  std::vector<Vec3> c;
  for (int i = 0; i < 8; ++i) c.emplace_back(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f);
  std::vector<Edge> e;
  for (Index i = 0; i < 8; ++i)
    for (Index bit : {1u, 2u, 4u})
      if (!(i & bit)) e.push_back({i, i | bit});
  return polyhedron_lines(c, e, pieces);
}

/// The L-shaped prism of tools::make_stepped_block: 12 corners, 18 edges, 8 faces.
LineMesh stepped_block_lines(int pieces) {
  const float profile[6][2] = {{-0.6f, -0.4f}, {0.6f, -0.4f}, {0.6f, 0}, {0, 0}, {0, 0.4f}, {-0.6f, 0.4f}};
  std::vector<Vec3> c;
  for (float z : {-0.35f, 0.35f})
    for (const auto& p : profile) c.emplace_back(p[0], p[1], z);
  std::vector<Edge> e;
  for (Index i = 0; i < 6; ++i) {
    e.push_back({i, (i + 1) % 6});
    e.push_back({6 + i, 6 + (i + 1) % 6});
    e.push_back({i, 6 + i});
  }
  return polyhedron_lines(c, e, pieces);
}

Vec3 point(const LineMesh& mesh, Index v) {
  return mesh.point(LineMesh::VertexHandle(static_cast<int>(v)));
}

/// The normal of the best plane through a loop is one axis, and every vertex is on that
/// plane: returns the axis (0, 1, 2) and the plane's coordinate, or axis -1 if not planar.
std::pair<int, float> axis_plane(const LineMesh& mesh, const std::vector<Index>& loop,
                                 float tolerance) {
  for (int axis = 0; axis < 3; ++axis) {
    float lo = 1e30f, hi = -1e30f;
    for (Index v : loop) {
      lo = std::min(lo, point(mesh, v)[axis]);
      hi = std::max(hi, point(mesh, v)[axis]);
    }
    if (hi - lo <= tolerance) return {axis, 0.5f * (lo + hi)};
  }
  return {-1, 0};
}

/// Every edge of the loops, counted.
std::map<Edge, int> edge_uses(const std::vector<std::vector<Index>>& loops) {
  std::map<Edge, int> uses;
  for (const auto& loop : loops)
    for (std::size_t i = 1; i < loop.size(); ++i)
      ++uses[{std::min(loop[i - 1], loop[i]), std::max(loop[i - 1], loop[i])}];
  return uses;
}

}  // namespace

TEST_CASE("face loops: the six squares of a cube's twelve edges") {
  const LineMesh mesh = cube_lines(4);
  const auto loops = face_loops(mesh);
  REQUIRE(loops.size() == 6);
  std::set<std::pair<int, float>> faces;
  for (const auto& loop : loops) {
    CHECK(loop.size() == 17);  // 4 edges of 4 pieces, first vertex repeated
    CHECK(loop.front() == loop.back());
    const auto plane = axis_plane(mesh, loop, 1e-6f);
    CHECK(plane.first >= 0);
    CHECK(std::abs(std::abs(plane.second) - 0.5f) < 1e-6f);
    faces.insert(plane);
  }
  CHECK(faces.size() == 6);  // each face once
  // Every edge bounds exactly two faces.
  const auto uses = edge_uses(loops);
  CHECK(uses.size() == mesh.n_edges());
  for (const auto& [edge, count] : uses) CHECK(count == 2);
}

TEST_CASE("face loops: the eight faces of a stepped block, concave crease included") {
  const LineMesh mesh = stepped_block_lines(3);
  const auto loops = face_loops(mesh);
  REQUIRE(loops.size() == 8);
  std::size_t l_shaped = 0;
  for (const auto& loop : loops) {
    CHECK(axis_plane(mesh, loop, 1e-6f).first >= 0);
    if (loop.size() == 6 * 3 + 1) ++l_shaped;  // the two L-shaped ends, 6 edges each
  }
  CHECK(l_shaped == 2);
  const auto uses = edge_uses(loops);
  CHECK(uses.size() == mesh.n_edges());
  for (const auto& [edge, count] : uses) CHECK(count == 2);
}

TEST_CASE("face loops: open ends, bridges and lone loops") {
  SECTION("a lone loop is one face loop; a tail on it is left out") {
    LineMesh mesh;
    std::vector<LineMesh::VertexHandle> v;
    for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(2, 2, 0)})
      v.push_back(mesh.add_vertex(p));
    for (auto [a, b] : std::vector<Edge>{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {2, 4}})
      mesh.new_edge(v[a], v[b]);
    const auto loops = face_loops(mesh);
    REQUIRE(loops.size() == 1);
    CHECK(loops[0].size() == 5);
    CHECK(std::find(loops[0].begin(), loops[0].end(), Index(4)) == loops[0].end());
  }
  SECTION("two squares joined by a bridge: two loops, the bridge in none") {
    LineMesh mesh;
    std::vector<LineMesh::VertexHandle> v;
    for (int s = 0; s < 2; ++s)
      for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)})
        v.push_back(mesh.add_vertex(p + Vec3(3.0f * s, 0, 0)));
    for (auto [a, b] : std::vector<Edge>{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {1, 4}})
      mesh.new_edge(v[a], v[b]);
    const auto loops = face_loops(mesh);
    CHECK(loops.size() == 2);
    CHECK(edge_uses(loops).count({1, 4}) == 0);
  }
  SECTION("chains without cycles, and no lines") {
    LineMesh mesh;
    auto a = mesh.add_vertex(Vec3(0, 0, 0)), b = mesh.add_vertex(Vec3(1, 0, 0)),
         c = mesh.add_vertex(Vec3(2, 0, 0));
    mesh.new_edge(a, b);
    mesh.new_edge(b, c);
    CHECK(face_loops(mesh).empty());
    CHECK(face_loops(LineMesh()).empty());
  }
}

namespace {

/// The faces of the unit cube (axis, side) bounded by one long loop of `lines`; -1 when a
/// loop does not lie on one face.
int cube_faces_bounded(const LineMesh& lines, std::set<std::pair<int, int>>& faces) {
  for (const auto& loop : face_loops(lines)) {
    const auto plane = axis_plane(lines, loop, 0.03f);
    if (plane.first < 0) return -1;  // a loop that crosses from one face to another
    if (loop.size() > 20) faces.insert({plane.first, plane.second > 0 ? 1 : -1});
  }
  return static_cast<int>(faces.size());
}

}  // namespace

TEST_CASE("face loops: the lines found on a sampled cube bound its six faces") {
  const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 8000, 7);
  // The lines before the crease test of step 7 (see the next case): the six faces, each by
  // one loop on its plane (small extra loops where the lines have a small cycle are
  // allowed, but no loop crosses from one face to another).
  Parameters p;
  p.polish.two_scale_crease_test = false;
  const Result result = extract_feature_lines(points, p);
  std::set<std::pair<int, int>> faces;
  CHECK(cube_faces_bounded(result.lines, faces) == 6);
  CHECK(face_loops(result.lines) == face_loops(result.lines));  // deterministic
}

// With the defaults (the crease test on): next to a corner the test's outer fit sees a
// third face and can fail a vertex or two of a crease. On this cube the x-edge's chain
// then bent down onto the z-edge for its last two vertices and ended on it, pointing
// along it, so one face loop ran across the corner; gap closing now cuts such a tail back
// (close_gaps.h) and joins the chain at the corner.
TEST_CASE("face loops: with the defaults, the sampled cube's six faces") {
  const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 8000, 7);
  const Result result = extract_feature_lines(points, {});
  std::set<std::pair<int, int>> faces;
  CHECK(cube_faces_bounded(result.lines, faces) == 6);
}

// The corners on other samplings: a junction of three creases' chains often sat a spacing
// or two along one of them, and the loop of a face that crease does not bound ran through
// it. Of the seeds 1 to 16 at 8000 points, 10 bounded all six faces before the tail cut
// and place_junctions_at_corners, 11 with the cut, 13 with both (bench/README).
TEST_CASE("face loops: with the defaults, the cube's faces on sixteen samplings") {
  int bounded = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 8000, seed);
    std::set<std::pair<int, int>> faces;
    bounded += cube_faces_bounded(extract_feature_lines(points, {}).lines, faces) == 6 ? 1 : 0;
  }
  CHECK(bounded >= 12);
}
