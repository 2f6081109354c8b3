// The branch-depth search shared by Algorithms 2 and 3. Private to the library.
#pragma once

#include "featurelines/feature_graph.h"

#include <cstddef>
#include <vector>

namespace featurelines::detail {

/// Longest simple path search with reusable scratch space, so that calling it at every
/// vertex of a graph costs no per-call allocation proportional to the graph.
class BranchDepthSearch {
 public:
  explicit BranchDepthSearch(std::size_t slot_count) : on_path_(slot_count, 0) {}

  /// See featurelines::branch_depth. Preconditions checked by the caller: `from` and
  /// `first` adjacent, cap >= 1.
  int depth(const FeatureGraph& graph, Index from, Index first, int cap);

 private:
  /// The number of edges, from `from` on, of the deepest path of a depth-first tree of
  /// the branch (capped): a simple path found in linear time. `from` marked on entry.
  int depth_first_tree_depth(const FeatureGraph& graph, Index from, Index first, int cap);

  struct Frame {
    Index vertex;
    std::size_t next;  ///< next neighbour to try
  };
  std::vector<char> on_path_;
  std::vector<Frame> stack_;
  std::vector<Index> entered_;
};

}  // namespace featurelines::detail
