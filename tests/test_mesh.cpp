// The OpenMesh containers of the interface (mesh.h): the lines carry their per-vertex data
// under the documented property names.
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
