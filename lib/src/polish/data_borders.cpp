// The border of the scanned region (see data_borders.h).
#include "featurelines/data_borders.h"

#include "featurelines/errors.h"


#include <algorithm>
#include <cmath>
#include <cstdint>

namespace featurelines {

DataBorder find_data_border(const IndexLists& one_rings, const std::vector<char>& on_hull) {
  const std::size_t n = one_rings.size();
  if (on_hull.size() != n)
    throw InvalidInput("find_data_border: one hull flag per 1-ring is needed");
  DataBorder border;
  border.is_border = on_hull;
  for (std::size_t i = 0; i < n; ++i) {
    if (!on_hull[i]) continue;
    ++border.point_count;
    for (Index q : one_rings[i])
      if (on_hull[q]) border.edges.emplace_back(std::min(Index(i), q), std::max(Index(i), q));
  }
  std::sort(border.edges.begin(), border.edges.end());
  border.edges.erase(std::unique(border.edges.begin(), border.edges.end()), border.edges.end());
  return border;
}

std::size_t remove_border_vertices(FeatureGraph& graph, const DataBorder& border,
                                   const IndexLists& one_rings, const Segmentation& segmentation,
                                   std::vector<Edge>* removed) {
  const std::size_t n = segmentation.segment_of_point.size();
  if (border.is_border.size() != n || one_rings.size() != n)
    throw InvalidInput("remove_border_vertices: the border belongs to another cloud");
  const std::size_t segments = segmentation.segment_count();
  // Per segment: its points on the border.
  std::vector<Index> near(segments, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (border.is_border[i]) ++near[segmentation.segment_of_point[i]];
  std::vector<char> on_border(graph.slot_count(), 0);
  std::size_t count = 0;
  for (Index v : graph.vertices())
    if (v < segments && 2 * near[v] >= segmentation.segment_size[v]) {
      on_border[v] = 1;
      ++count;
    }
  if (removed)
    for (const Edge& e : graph.edges())
      if (on_border[e.first] && on_border[e.second]) removed->push_back(e);
  for (Index v = 0; v < Index(on_border.size()); ++v)
    if (on_border[v]) graph.remove_vertex(v);
  return count;
}

LineMesh border_line_mesh(const std::vector<Vec3>& points, const DataBorder& border) {
  LineMesh lines;
  std::vector<LineMesh::VertexHandle> handle(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (border.is_border[i]) handle[i] = lines.add_vertex(points[i]);
  for (const Edge& e : border.edges) lines.new_edge(handle[e.first], handle[e.second]);
  return lines;
}

}  // namespace featurelines
