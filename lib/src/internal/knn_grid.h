// Private to the library: the uniform grid of cells that answers step 1's k-NN queries
// (the KD-tree of knn_tree.h takes the few it cannot settle). Same answer as the tree:
// the k smallest by (squared distance in double, rank), exactly; only the candidates differ.
#pragma once

#include "featurelines/types.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace featurelines::detail {

class Grid;

class KnnGrid {
 public:
  /// The largest k the grid answers (its per-query buffer); above it the tree does all.
  static constexpr std::size_t kMaxK = 64;

  KnnGrid();
  ~KnnGrid();
  KnnGrid(const KnnGrid&) = delete;
  KnnGrid& operator=(const KnnGrid&) = delete;

  /// False when the grid cannot be used (a non-finite coordinate): the tree does it all.
  bool build(const std::vector<Vec3>& points);

  /// The groups of more than `limit` exactly equal points, each as its input indices in
  /// rank order; groups in order of their lowest rank.
  std::vector<std::vector<Index>> duplicate_groups(std::size_t limit, const Index* rank) const;

  /// The k nearest (k <= kMaxK) of every point the grid can settle, written to
  /// items[i * k ...] by (distance, rank; the index when rank is null), cells in parallel,
  /// each query writing only its own k slots (the same for any schedule). Returns the
  /// queries it could not settle, in index order.
  std::vector<Index> query_all(std::size_t k, const Index* rank, Index* items) const;

 private:
  std::unique_ptr<Grid> grid_;
};

}  // namespace featurelines::detail
