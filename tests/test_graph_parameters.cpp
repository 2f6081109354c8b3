// The options of steps 2 to 6 (graph_parameters.h), each doing what its comment says on a
// cloud whose answer is known.
#include "featurelines/graph_parameters.h"
#include "featurelines/pipeline.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

using namespace featurelines;

namespace {

/// A cube of 12,000 samples with its exact face normals.
std::vector<Vec3> cube_cloud_with_normals(std::vector<Vec3>& normals) {
  const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 12000, 3);
  normals.clear();
  for (const Vec3& p : points) {
    int axis = 0;
    for (int d = 1; d < 3; ++d)
      if (std::abs(p[d]) > std::abs(p[axis])) axis = d;
    Vec3 n(0, 0, 0);
    n[axis] = p[axis] > 0 ? 1.0f : -1.0f;
    normals.push_back(n);
  }
  return points;
}

}  // namespace

TEST_CASE("exact input normals: a cube gives its lines (the size threshold is capped)") {
  std::vector<Vec3> normals;
  const std::vector<Vec3> points = cube_cloud_with_normals(normals);
  Parameters parameters;
  parameters.segmentation.normals = NormalEstimation::input;
  const Result result = extract_feature_lines(points, parameters, {}, &normals);
  // Exact normals: region growing makes one segment per face; the paper's mean size would
  // make the faces below it small and give no line at all.
  CHECK(result.report.large_segment_size < 12000 / 6 * 9 / 10);  // below every face's size
  REQUIRE(result.lines.n_edges() > 0);
  // Every line vertex lies near a cube edge (two coordinates at +-0.5), and every one of the
  // 12 edges is reached.
  std::set<std::pair<int, int>> edges_reached;  // (free axis, signs of the two others)
  for (auto v : result.lines.vertices()) {
    const Vec3 p = result.lines.point(v);
    int on_faces = 0, free_axis = 0, signs = 0;
    for (int d = 0; d < 3; ++d) {
      if (std::abs(std::abs(p[d]) - 0.5f) < 0.05f) {  // 2 point spacings
        ++on_faces;
        signs = 2 * signs + (p[d] > 0 ? 1 : 0);
      } else {
        free_axis = d;
      }
    }
    if (on_faces < 2) UNSCOPED_INFO("off the edges: " << p);
    CHECK(on_faces >= 2);
    if (on_faces == 2) edges_reached.insert({free_axis, signs});
  }
  CHECK(edges_reached.size() == 12);
  CHECK(face_loops(result.lines).size() >= 6);
}

TEST_CASE("graph parameters: the paper's plain mean on exact normals makes every face small") {
  std::vector<Vec3> normals;
  const std::vector<Vec3> points = cube_cloud_with_normals(normals);
  Parameters parameters;
  parameters.segmentation.normals = NormalEstimation::input;
  parameters.graph.plain_mean_segment_size = true;
  const Result result = extract_feature_lines(points, parameters, {}, &normals);
  // Region growing makes one segment per face: the paper's mean is a face's size,
  // 12000 / 6, every segment counts as small and no line is found (what the cap of the
  // test above avoids).
  CHECK(result.report.large_segment_size == 12000 / 6);
  CHECK(result.report.small_segment_count == result.report.segment_count);
  CHECK(result.lines.n_edges() == 0);
}

TEST_CASE("graph parameters: a given large_segment_size is the small/large threshold") {
  const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 8000, 7);
  Parameters parameters;
  parameters.graph.large_segment_size = 37;
  const Result result = extract_feature_lines(points, parameters);
  CHECK(result.report.large_segment_size == 37);
  std::vector<std::size_t> size(result.segment_is_large.size(), 0);
  for (Index s : result.segment_of_point) ++size[s];
  std::size_t small = 0;
  for (std::size_t s = 0; s < size.size(); ++s) {
    INFO("segment " << s << " of " << size[s] << " points");
    CHECK(bool(result.segment_is_large[s]) == (size[s] >= 37));
    small += result.segment_is_large[s] ? 0 : 1;
  }
  CHECK(result.report.small_segment_count == small);
}
