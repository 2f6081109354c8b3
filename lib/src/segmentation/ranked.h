// Private to the library: the step-1 stages on points stored in Morton order (see
// internal/spatial_order.h), giving bit for bit the results of the input order.
#pragma once

#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines::detail {

/// k_nearest_neighbors, ties broken by rank[i] instead of i (rank: a permutation; null
/// means the identity). The lists hold indices into `points`, ordered by (distance, rank).
IndexLists k_nearest_neighbors_ranked(const std::vector<Vec3>& points, int k,
                                      const Index* rank);

/// neighbors_across_scan_lines in place (no copy of the lists), candidates ordered by
/// (distance, rank; the index when rank is null); returns the number of lists rewritten.
std::size_t complete_across_scan_lines(const std::vector<Vec3>& points, IndexLists& k_neighbors,
                                       const Index* rank, const std::vector<char>* excluded);

/// one_ring_neighborhoods, each list sorted by rank instead of by index. `on_hull`, if
/// given, receives per point whether it lies on the hull of its projected neighbours (its
/// Voronoi cell reaches beyond twice the farthest one).
IndexLists one_ring_neighborhoods_ranked(const std::vector<Vec3>& points,
                                         const IndexLists& k_neighbors, const Index* rank,
                                         std::vector<char>* on_hull = nullptr);

/// grow_regions on points stored in another order: position i holds input point rank[i]
/// (position[rank[i]] == i), the 1-rings (sorted by rank) and normals are in storage
/// order (both null: stored in the input order). The segments, their ids and sizes are
/// those grow_regions gives on the input order; the labels are per stored point.
Segmentation grow_regions_ranked(const IndexLists& one_rings, const std::vector<Vec3>& normals,
                                 const SegmentationParameters& parameters, const Index* rank,
                                 const Index* position);

}  // namespace featurelines::detail
