// k nearest neighbours (the first part of step 1, section 2.2): a uniform grid of cells in
// Morton order (knn_grid.h), with a nanoflann KD-tree (knn_tree.h) for the rare queries the
// grid cannot settle.
//
// The paper (figure 8) notes that on perfectly aligned points the k-th neighbour is an
// arbitrary choice among equidistant points. Here that choice is made deterministic: the
// neighbours are the k smallest by (squared distance, index), exactly, whatever the tree
// layout or the thread count.
#include "featurelines/errors.h"
#include "featurelines/segmentation.h"

#include "internal/knn_grid.h"
#include "internal/knn_tree.h"
#include "internal/large_buffers.h"
#include "segmentation/ranked.h"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace featurelines {

using detail::KnnGrid;
using detail::tree_neighbors;

namespace {

/// The k nearest of every point of a cloud with groups of more than k+1 equal points
/// (`groups`, see KnnGrid::duplicate_groups), exactly as if searched on the whole cloud, in
/// time proportional to the cloud: a search among all copies would compare each copy with
/// every other. Within a group every distance is 0, so ties go by rank: a copy among its
/// group's k+1 lowest ranks has the other k of them as its neighbours, any other copy the
/// k lowest; and a point outside the group can take at most k copies, the k lowest. So the
/// k+1 lowest copies stand for the group in the search; the other copies get the k lowest.
IndexLists neighbors_without_large_duplicate_groups(
    const std::vector<Vec3>& points, std::size_t kk, const Index* rank,
    const std::vector<std::vector<Index>>& groups) {
  const std::size_t n = points.size();
  std::vector<char> dropped(n, 0);
  for (const auto& group : groups)
    for (std::size_t j = kk + 1; j < group.size(); ++j) dropped[group[j]] = 1;
  std::vector<Index> kept;  // index in the reduced cloud -> input index, in input order
  for (std::size_t i = 0; i < n; ++i)
    if (!dropped[i]) kept.push_back(Index(i));
  std::vector<Vec3> reduced(kept.size());
  std::vector<Index> reduced_rank(kept.size());
  for (std::size_t r = 0; r < kept.size(); ++r) {
    reduced[r] = points[kept[r]];
    reduced_rank[r] = rank ? rank[kept[r]] : kept[r];  // same order as the ranks they stand for
  }
  const IndexLists found =
      detail::k_nearest_neighbors_ranked(reduced, int(kk), reduced_rank.data());

  IndexLists result;
  result.offsets.resize(n + 1);
  for (std::size_t i = 0; i <= n; ++i) result.offsets[i] = Index(i * kk);
  detail::reserve_large(result.items, n * kk);
  result.items.resize(n * kk);
  for (std::size_t r = 0; r < kept.size(); ++r) {
    Index* out = result.items.data() + std::size_t(kept[r]) * kk;
    for (Index q : found[r]) *out++ = kept[q];
  }
  for (const auto& group : groups)
    for (std::size_t j = kk + 1; j < group.size(); ++j)
      std::copy(group.begin(), group.begin() + std::ptrdiff_t(kk),
                result.items.begin() + std::ptrdiff_t(std::size_t(group[j]) * kk));
  return result;
}

}  // namespace

IndexLists k_nearest_neighbors(const std::vector<Vec3>& points, int k) {
  return detail::k_nearest_neighbors_ranked(points, k, nullptr);
}

IndexLists detail::k_nearest_neighbors_ranked(const std::vector<Vec3>& points, int k,
                                              const Index* rank) {
  if (k < 1)
    throw InvalidInput("the number of nearest neighbours k must be at least 1 (got " +
                       std::to_string(k) + ")");
  const std::size_t n = points.size();
  if (n < std::size_t(k) + 1)
    throw InvalidInput("the point cloud has " + std::to_string(n) +
                       " points; at least k+1 = " + std::to_string(std::size_t(k) + 1) +
                       " are needed");
  const std::size_t kk = std::size_t(k);
  if (n * kk > std::numeric_limits<Index>::max())
    throw InvalidInput("the point cloud has " + std::to_string(n) + " points; with k = " +
                       std::to_string(k) + " their neighbour lists exceed the 32-bit index range");

  IndexLists result;
  detail::reserve_large(result.offsets, n + 1);
  result.offsets.resize(n + 1);
  for (std::size_t i = 0; i <= n; ++i) result.offsets[i] = Index(i * kk);
  detail::reserve_large(result.items, n * kk);
  result.items.resize(n * kk);

  KnnGrid grid;
  const bool grid_usable = grid.build(points);
  if (grid_usable) {
    std::vector<std::vector<Index>> groups = grid.duplicate_groups(kk + 1, rank);
    if (!groups.empty()) return neighbors_without_large_duplicate_groups(points, kk, rank, groups);
  }
  if (kk > KnnGrid::kMaxK || !grid_usable) {
    tree_neighbors(points, kk, nullptr, rank, result.items.data());
    return result;
  }
  // The grid answers in parallel; the few queries it cannot settle go to the tree.
  const std::vector<Index> unsettled = grid.query_all(kk, rank, result.items.data());
  if (!unsettled.empty()) tree_neighbors(points, kk, &unsettled, rank, result.items.data());
  return result;
}

}  // namespace featurelines
