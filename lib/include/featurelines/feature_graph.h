// The graph that steps 3 to 7 transform: vertices are small segments, at the positions
// of their representative points (moved by step 7); edges are pieces of feature lines.
#pragma once

#include "featurelines/types.h"

#include <vector>

namespace featurelines {

/// An undirected simple graph on vertex slots 0..slot_count-1 (segment ids), of which a
/// subset is present. Adjacency lists are kept sorted, so every traversal is deterministic.
/// Each slot has a position (the graph owns them, so they cannot get out of step).
/// Misuse (a vertex slot out of range, a loop edge) is a program error: std::logic_error.
class FeatureGraph {
 public:
  FeatureGraph() = default;
  /// `slot_count` absent slots, all at the origin.
  explicit FeatureGraph(std::size_t slot_count);
  /// One absent slot per position.
  explicit FeatureGraph(std::vector<Vec3> positions);

  std::size_t slot_count() const { return present_.size(); }
  std::size_t vertex_count() const { return vertex_count_; }
  std::size_t edge_count() const { return edge_count_; }

  void add_vertex(Index v);
  /// Appends a new, present vertex slot (a vertex that is no segment, e.g. a corner made by
  /// close_gaps) at `position` and returns its index.
  Index add_slot(const Vec3& position);
  /// Removes the vertex and its edges.
  void remove_vertex(Index v);
  bool has_vertex(Index v) const { return present_[v] != 0; }

  /// The position of slot v (present or not).
  const Vec3& position(Index v) const { return positions_[v]; }
  void set_position(Index v, const Vec3& position);
  /// Positions per slot.
  const std::vector<Vec3>& positions() const { return positions_; }

  /// Adds the edge (and its end vertices if absent). Adding an existing edge does nothing.
  void add_edge(Index a, Index b);
  void remove_edge(Index a, Index b);
  bool has_edge(Index a, Index b) const;

  const std::vector<Index>& neighbors(Index v) const { return adjacency_[v]; }
  std::size_t degree(Index v) const { return adjacency_[v].size(); }

  /// Present vertices, increasing.
  std::vector<Index> vertices() const;
  /// Edges (a < b), sorted.
  std::vector<Edge> edges() const;

 private:
  std::vector<std::vector<Index>> adjacency_;
  std::vector<char> present_;
  std::vector<Vec3> positions_;
  std::size_t vertex_count_ = 0;
  std::size_t edge_count_ = 0;
};

/// Connected components of the present vertices: component id per slot (absent: -1 as
/// Index max), ids numbered in order of their smallest vertex.
std::vector<Index> connected_components(const FeatureGraph& graph, std::size_t* count);

}  // namespace featurelines
