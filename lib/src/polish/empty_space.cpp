// No line edge across empty space (see empty_space.h).
#include "featurelines/empty_space.h"

#include "featurelines/errors.h"

#include <algorithm>

namespace featurelines {

std::vector<double> segment_spacing(const std::vector<Vec3>& points, const IndexLists& one_rings,
                                    const Segmentation& segmentation) {
  const std::size_t n = points.size();
  if (one_rings.size() != n || segmentation.segment_of_point.size() != n)
    throw InvalidInput("segment_spacing: one 1-ring and one segment per point are needed");
  std::vector<double> sum(segmentation.segment_count(), 0.0);
  std::vector<Index> count(segmentation.segment_count(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const IndexRange ring = one_rings[i];
    if (ring.empty()) continue;
    double d = 0;
    for (Index q : ring) d += (points[q] - points[i]).norm();
    const Index s = segmentation.segment_of_point[i];
    sum[s] += d / double(ring.size());
    ++count[s];
  }
  for (std::size_t s = 0; s < sum.size(); ++s) sum[s] = count[s] ? sum[s] / count[s] : 0.0;
  return sum;
}

std::size_t remove_long_edges(FeatureGraph& graph, const std::vector<Vec3>& positions,
                              const std::vector<double>& spacing, double factor) {
  if (!(factor > 0)) return 0;
  const auto spacing_of = [&](Index v) {
    if (v < spacing.size()) return spacing[v];
    double s = 0;
    for (Index w : graph.neighbors(v))
      if (w < spacing.size()) s = std::max(s, spacing[w]);
    return s;
  };
  std::vector<Edge> long_edges;
  for (const Edge& e : graph.edges()) {
    const double local = std::max(spacing_of(e.first), spacing_of(e.second));
    if (local > 0 && (positions[e.first] - positions[e.second]).norm() > factor * local)
      long_edges.push_back(e);
  }
  for (const Edge& e : long_edges) graph.remove_edge(e.first, e.second);
  return long_edges.size();
}

}  // namespace featurelines
