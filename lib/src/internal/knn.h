// Private to the library: the k-NN search of step 1 on points stored in another order.
#pragma once

#include "featurelines/types.h"

#include <vector>

namespace featurelines::detail {

/// k_nearest_neighbors, ties broken by rank[i] instead of i (rank: a permutation; null
/// means the identity). The lists hold indices into `points`, ordered by (distance, rank).
IndexLists k_nearest_neighbors_ranked(const std::vector<Vec3>& points, int k,
                                      const Index* rank);

}  // namespace featurelines::detail
