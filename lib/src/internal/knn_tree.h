// Private to the library: nanoflann's KD-tree for step 1's k-NN queries the grid
// (knn_grid.h) cannot settle, or all of them when the grid cannot be used. Same answer as
// the grid: the k smallest by (squared distance in double, rank), exactly.
#pragma once

#include "featurelines/types.h"

#include <cstddef>
#include <vector>

namespace featurelines::detail {

/// The k nearest of the given queries (all points, in the tree's leaf order, when `queries`
/// is null), each written to items[i * k ...] by (distance, rank; the index when rank is
/// null), the query itself left out. `compact`: query s of `queries` writes to
/// items[s * k ...] instead (a buffer for the queries only).
void tree_neighbors(const std::vector<Vec3>& points, std::size_t kk,
                    const std::vector<Index>* queries, const Index* rank, Index* items,
                    bool compact = false);

}  // namespace featurelines::detail
