// Hand-built graphs for the tests of steps 2 to 6 (no step 1 involved).
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/segment_graph.h"

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <vector>

namespace fixtures {

using featurelines::Edge;
using featurelines::FeatureGraph;
using featurelines::Index;
using featurelines::IndexLists;
using featurelines::SegmentGraph;
using featurelines::Vec3;

/// A position from double literals.
inline Vec3 P(double x, double y, double z = 0) { return Vec3(float(x), float(y), float(z)); }

inline double distance(const Vec3& a, const Vec3& b) { return double((a - b).norm()); }

/// Whether two position lists are the same bit for bit (nothing moved, not even by rounding).
inline bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

/// Positions `first`, `first + step`, ... on the line from `start`.
inline void put_line(std::vector<Vec3>& positions, Index first, int count, const Vec3& start,
                     const Vec3& step) {
  for (int i = 0; i < count; ++i) positions[first + Index(i)] = start + step * float(i);
}

/// A feature graph on `slots` slots with the given vertices and edges.
inline FeatureGraph make_graph(std::size_t slots, const std::vector<Edge>& edges,
                               std::initializer_list<Index> isolated = {}) {
  FeatureGraph g(slots);
  for (const Edge& e : edges) g.add_edge(e.first, e.second);
  for (Index v : isolated) g.add_vertex(v);
  return g;
}

/// The same with one slot per position.
inline FeatureGraph make_graph(const std::vector<Vec3>& positions, const std::vector<Edge>& edges,
                               std::initializer_list<Index> isolated = {}) {
  FeatureGraph g(positions);
  for (const Edge& e : edges) g.add_edge(e.first, e.second);
  for (Index v : isolated) g.add_vertex(v);
  return g;
}

/// `graph` with its slots at `positions` (one per slot), vertices and edges unchanged.
inline FeatureGraph placed(const FeatureGraph& graph, const std::vector<Vec3>& positions) {
  FeatureGraph g(positions);
  for (Index v : graph.vertices()) g.add_vertex(v);
  for (const Edge& e : graph.edges()) g.add_edge(e.first, e.second);
  return g;
}

/// Edges of a path through the listed vertices.
inline std::vector<Edge> path(std::initializer_list<Index> vertices) {
  std::vector<Edge> result;
  const std::vector<Index> v(vertices);
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    result.emplace_back(std::min(v[i], v[i + 1]), std::max(v[i], v[i + 1]));
  return result;
}

inline std::vector<Edge> path_range(Index first, Index last) {
  std::vector<Edge> result;
  for (Index v = first; v < last; ++v) result.emplace_back(v, v + 1);
  return result;
}

inline std::vector<Edge> concat(std::vector<Edge> a, const std::vector<Edge>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

inline std::vector<Edge> sorted(std::vector<Edge> edges) {
  for (Edge& e : edges)
    if (e.first > e.second) std::swap(e.first, e.second);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/// Symmetric, sorted adjacency lists from an edge list.
inline IndexLists adjacency(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::vector<Index>> lists(n);
  for (const Edge& e : edges) {
    lists[e.first].push_back(e.second);
    lists[e.second].push_back(e.first);
  }
  IndexLists result;
  for (auto& l : lists) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    result.append(l.begin(), l.end());
  }
  return result;
}

/// A hand-made G_all: positions, which segments are large, edges.
inline SegmentGraph make_segment_graph(const std::vector<Vec3>& positions,
                                       const std::vector<char>& is_large,
                                       const std::vector<Edge>& edges) {
  SegmentGraph g;
  g.representative_point = positions;
  g.is_large = is_large;
  g.size.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) g.size[i] = is_large[i] ? 100 : 1;
  g.large_segment_size = 50;
  g.neighbors = adjacency(positions.size(), edges);
  return g;
}

/// Index lists from a vector of vectors.
inline IndexLists lists(const std::vector<std::vector<Index>>& v) {
  IndexLists result;
  for (const auto& l : v) result.append(l.begin(), l.end());
  return result;
}

inline std::vector<Index> as_vector(featurelines::IndexRange r) {
  return std::vector<Index>(r.begin(), r.end());
}

}  // namespace fixtures
