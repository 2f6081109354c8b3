// Splitting the line graph into polylines, the form a CAD user bounds patches with.
#include "featurelines/pipeline.h"

#include <algorithm>

namespace featurelines {

std::vector<std::vector<Index>> polylines(const LineMesh& lines) {
  const std::size_t n = lines.n_vertices();
  // Adjacency as edge ids per vertex (CSR), so each edge is walked exactly once.
  std::vector<Index> degree(n, 0);
  std::vector<Edge> ends;
  ends.reserve(lines.n_edges());
  for (auto e : lines.edges()) {
    const Index a = lines.from_vertex_handle(lines.halfedge_handle(e, 0)).idx();
    const Index b = lines.to_vertex_handle(lines.halfedge_handle(e, 0)).idx();
    ends.emplace_back(a, b);
    ++degree[a];
    ++degree[b];
  }
  std::vector<Index> offset(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) offset[v + 1] = offset[v] + degree[v];
  std::vector<Index> incident(offset[n]);
  std::vector<Index> fill(offset.begin(), offset.end() - 1);
  for (Index e = 0; e < ends.size(); ++e) {
    incident[fill[ends[e].first]++] = e;
    incident[fill[ends[e].second]++] = e;
  }

  std::vector<char> used(ends.size(), 0);
  std::vector<std::vector<Index>> result;
  auto walk = [&](Index start, Index edge) {
    std::vector<Index> line{start};
    Index v = start;
    while (true) {
      used[edge] = 1;
      v = ends[edge].first == v ? ends[edge].second : ends[edge].first;
      line.push_back(v);
      if (degree[v] != 2 || v == start) break;
      const Index e0 = incident[offset[v]], e1 = incident[offset[v] + 1];
      edge = used[e0] ? e1 : e0;
      if (used[edge]) break;
    }
    result.push_back(std::move(line));
  };
  // Open chains and chains between junctions first, then the pure cycles.
  for (Index v = 0; v < n; ++v)
    if (degree[v] != 2)
      for (Index i = offset[v]; i < offset[v + 1]; ++i)
        if (!used[incident[i]]) walk(v, incident[i]);
  for (Index v = 0; v < n; ++v)
    for (Index i = offset[v]; i < offset[v + 1]; ++i)
      if (!used[incident[i]]) walk(v, incident[i]);
  return result;
}

}  // namespace featurelines
