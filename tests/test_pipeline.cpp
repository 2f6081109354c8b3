// The composed pipeline: report, progress and cancellation, the paper-only switches, and
// the polyline decomposition of the output.
#include "featurelines/errors.h"
#include "featurelines/pipeline.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"
#include "internal/parallel.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace featurelines;

namespace {

const std::vector<Vec3>& cube_cloud() {
  static const std::vector<Vec3> cloud =
      tools::sample_surface(tools::make_cube().mesh, 8000, 7);
  return cloud;
}

LineMesh line_mesh(const std::vector<Vec3>& points, const std::vector<Edge>& edges) {
  LineMesh mesh;
  std::vector<LineMesh::VertexHandle> v;
  for (const Vec3& p : points) v.push_back(mesh.add_vertex(p));
  for (const Edge& e : edges) mesh.new_edge(v[e.first], v[e.second]);
  return mesh;
}

}  // namespace

TEST_CASE("pipeline: the report mirrors the paper's tables") {
  const Result result = extract_feature_lines(cube_cloud(), Parameters{});
  const Report& r = result.report;
  CHECK(r.point_count == cube_cloud().size());
  CHECK(r.g_all.vertices == r.segment_count);
  CHECK(r.g_large_neighbors.vertices == r.g_all.vertices);
  CHECK(r.g_pruned_mst.vertices == r.small_segment_count);
  // Pruning and the removal of wrong endings remove edges, never vertices (Table 1).
  CHECK(r.g_pruned_branches.vertices == r.g_pruned_mst.vertices);
  CHECK(r.g_pruned_branches.edges <= r.g_pruned_mst.edges);
  CHECK(r.g_grown_wrong_endings.edges <= r.g_pruned_branches.edges);
  CHECK(r.g_polished.vertices == result.lines.n_vertices());
  CHECK(r.g_polished.edges == result.lines.n_edges());
  CHECK(result.normals.size() == cube_cloud().size());
  CHECK(result.segment_of_point.size() == cube_cloud().size());
  const std::string table1 = format_table1(r), table2 = format_table2(r);
  for (const char* column : {"G_all", "G_large_nb", "G_pr_mst", "G_pr_branch", "G_grown^1",
                             "G_grown^2", "G_clean", "Edges", "Vertices"})
    CHECK(table1.find(column) != std::string::npos);
  CHECK(table2.find("Segment") != std::string::npos);
}

TEST_CASE("pipeline: without the steps of our own, the output is the paper's G_clean") {
  Parameters paper;
  paper.segmentation.peel_crease_boundaries = false;
  paper.polish.enabled = false;
  const Result result = extract_feature_lines(cube_cloud(), paper);
  CHECK(result.lines.n_vertices() == result.report.g_clean.vertices);
  CHECK(result.lines.n_edges() == result.report.g_clean.edges);
  // Every line vertex is then a representative point of a small segment.
  for (Index segment : result.line_vertex_segment) {
    REQUIRE(segment < result.segment_is_large.size());
    CHECK_FALSE(result.segment_is_large[segment]);
  }
}

TEST_CASE("pipeline: progress is reported and can cancel") {
  std::vector<double> fractions;
  extract_feature_lines(cube_cloud(), Parameters{}, [&](double fraction, const char*) {
    fractions.push_back(fraction);
    return true;
  });
  REQUIRE(fractions.size() >= 7);
  CHECK(fractions.front() == 0.0);
  CHECK(fractions.back() == 1.0);
  for (std::size_t i = 1; i < fractions.size(); ++i) CHECK(fractions[i] >= fractions[i - 1]);

  CHECK_THROWS_AS(extract_feature_lines(cube_cloud(), Parameters{},
                                        [](double fraction, const char*) {
                                          return fraction < 0.5;
                                        }),
                  Cancelled);
}

TEST_CASE("pipeline: the parts of step 1 report progress and can cancel") {
  // Step 1 is most of the time on big clouds: its parts report on their own.
  std::vector<std::string> steps;
  std::vector<double> fractions;
  extract_feature_lines(cube_cloud(), Parameters{}, [&](double fraction, const char* step) {
    steps.emplace_back(step);
    fractions.push_back(fraction);
    return true;
  });
  const std::vector<std::string> parts = {"k nearest neighbours", "1-rings", "normals",
                                          "region growing"};
  auto at = steps.begin();
  for (const std::string& part : parts) {
    at = std::find(at, steps.end(), part);
    REQUIRE(at != steps.end());  // every part, in this order
    const double fraction = fractions[std::size_t(at - steps.begin())];
    CHECK(fraction > 0.0);
    CHECK(fraction < 0.70);  // before G_all
  }

  // Cancelled in the middle of step 1, at the first part after the neighbours.
  int calls = 0;
  CHECK_THROWS_AS(extract_feature_lines(cube_cloud(), Parameters{},
                                        [&](double, const char* step) {
                                          ++calls;
                                          return std::string(step) != "1-rings";
                                        }),
                  Cancelled);
  CHECK(calls == 3);  // segmentation, neighbours, 1-rings: nothing after
}

TEST_CASE("pipeline: the thread count does not change the result") {
  Parameters one, two;
  one.threads = 1;
  two.threads = 2;
  const Result a = extract_feature_lines(cube_cloud(), one);
  const Result b = extract_feature_lines(cube_cloud(), two);
  REQUIRE(a.lines.n_vertices() == b.lines.n_vertices());
  REQUIRE(a.lines.n_edges() == b.lines.n_edges());
  for (auto v : a.lines.vertices()) CHECK(a.lines.point(v) == b.lines.point(v));
  CHECK(a.segment_of_point == b.segment_of_point);
}

TEST_CASE("pipeline: the parallel paths give the serial result, with 1 and 2 threads") {
  // The cube has far fewer points than the threshold above which the per-point loops run
  // in parallel (internal/parallel.h); lowered to 0, every one of them does.
  Parameters one, two;
  one.threads = 1;
  two.threads = 2;
  const Result serial = extract_feature_lines(cube_cloud(), two);
  for (const Parameters* p : {&one, &two}) {
    Result parallel;
    {
      const detail::ParallelMinimumForTests everything_parallel(0);
      parallel = extract_feature_lines(cube_cloud(), *p);
    }
    INFO("threads " << p->threads);
    REQUIRE(parallel.lines.n_vertices() == serial.lines.n_vertices());
    REQUIRE(parallel.lines.n_edges() == serial.lines.n_edges());
    for (auto v : serial.lines.vertices()) CHECK(parallel.lines.point(v) == serial.lines.point(v));
    for (auto e : serial.lines.edges()) {
      CHECK(parallel.lines.from_vertex_handle(parallel.lines.halfedge_handle(e, 0)) ==
            serial.lines.from_vertex_handle(serial.lines.halfedge_handle(e, 0)));
      CHECK(parallel.lines.to_vertex_handle(parallel.lines.halfedge_handle(e, 0)) ==
            serial.lines.to_vertex_handle(serial.lines.halfedge_handle(e, 0)));
    }
    CHECK(parallel.segment_of_point == serial.segment_of_point);
  }
}

TEST_CASE("pipeline: polylines") {
  SECTION("a closed loop repeats its first vertex") {
    const LineMesh square = line_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                                      {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
    const auto lines = polylines(square);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].size() == 5);
    CHECK(lines[0].front() == lines[0].back());
  }
  SECTION("a chain runs from end to end") {
    const LineMesh chain = line_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{1, 2}, {0, 1}});
    const auto lines = polylines(chain);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0] == std::vector<Index>{0, 1, 2});
  }
  SECTION("a junction splits the lines, a loop hanging on it stays one line") {
    // A T: centre 0 with arms to 1, 2, 3; and a triangle 3-4-5 hanging at 3.
    const LineMesh t = line_mesh(
        {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0.5f, 2, 0}, {-0.5f, 2, 0}},
        {{0, 1}, {0, 2}, {0, 3}, {3, 4}, {4, 5}, {5, 3}});
    const auto lines = polylines(t);
    CHECK(lines.size() == 4);
    std::size_t edges = 0;
    for (const auto& line : lines) edges += line.size() - 1;
    CHECK(edges == 6);
  }
  SECTION("no lines") { CHECK(polylines(LineMesh()).empty()); }
}
