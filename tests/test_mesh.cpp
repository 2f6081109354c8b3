// The OpenMesh containers of the interface (mesh.h): the lines carry their per-vertex data
// under the documented property names, and the faces of an input mesh are ignored.
#include "featurelines/mesh.h"
#include "featurelines/pipeline.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include <OpenMesh/Core/Utils/PropertyManager.hh>

#include <vector>

using namespace featurelines;

TEST_CASE("line mesh: the segment of each vertex as a named OpenMesh property") {
  const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 8000, 7);
  const Result result = extract_feature_lines(points, {});
  REQUIRE(result.lines.n_vertices() > 0);
  REQUIRE(OpenMesh::hasProperty<OpenMesh::VertexHandle, int>(result.lines, kLineSegmentProperty));
  auto segment = OpenMesh::getProperty<OpenMesh::VertexHandle, int>(
      const_cast<LineMesh&>(result.lines), kLineSegmentProperty);
  for (auto v : result.lines.vertices()) {
    const Index s = result.line_vertex_segment[v.idx()];
    CHECK(segment[v] == (s == kNoSegment ? -1 : static_cast<int>(s)));
  }
}

TEST_CASE("point cloud mesh: faces are ignored, the lines have none") {
  const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 8000, 7);
  PointCloudMesh cloud, with_faces;
  std::vector<PointCloudMesh::VertexHandle> v;
  for (const Vec3& p : points) {
    cloud.add_vertex(p);
    v.push_back(with_faces.add_vertex(p));
  }
  for (std::size_t i = 0; i + 2 < 300; i += 3) with_faces.add_face(v[i], v[i + 1], v[i + 2]);
  REQUIRE(with_faces.n_faces() == 100);
  const Result plain = extract_feature_lines(cloud, Parameters{});
  const Result faced = extract_feature_lines(with_faces, Parameters{});
  REQUIRE(plain.lines.n_edges() > 0);
  CHECK(plain.lines.n_faces() == 0);
  CHECK(faced.lines.n_vertices() == plain.lines.n_vertices());
  CHECK(faced.lines.n_edges() == plain.lines.n_edges());
  for (auto w : plain.lines.vertices()) CHECK(faced.lines.point(w) == plain.lines.point(w));
}
