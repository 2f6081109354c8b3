// Ours, before step 1 (issue 12): points off the surface. A scanner records stray returns
// (dust, reflections, mixed pixels); in the paper's method each becomes a one-point
// segment, a feature candidate, and grow and connect shoots lines out to it. A point is an
// outlier when its neighbourhood says it is not on the surface the others sample, judged
// only by ratios of distances, so at any scale and any density.
#pragma once

#include "featurelines/types.h"

#include <vector>

namespace featurelines {

struct OutlierParameters {
  /// A point is an outlier when the mean distance to its k nearest neighbours exceeds
  /// this factor times the lower quartile of the same distance over those neighbours (it
  /// stands apart from the surface they sample).
  double local_ratio = 3.0;
  /// ... or exceeds this factor times the median of that distance over the whole cloud
  /// (a group of stray points far from the surface, whose neighbours are each other).
  double global_ratio = 5.0;
  /// ... or lies farther than this factor times that median from the least-squares plane
  /// of its neighbours (a stray point near the surface).
  double plane_ratio = 1.2;
};

/// Per point: 1 for an outlier, 0 for a surface point. `k_neighbors` are the k nearest
/// neighbours of each point (the point excluded). Deterministic, independent of the order
/// of the lists' storage and of the thread count.
std::vector<char> find_outliers(const std::vector<Vec3>& points, const IndexLists& k_neighbors,
                                const OutlierParameters& parameters = {});

/// The lists without the outliers: every outlier is removed from every list and its own
/// list is emptied, so that it takes no part in anything built from them.
IndexLists without_outliers(const IndexLists& lists, const std::vector<char>& outlier);

}  // namespace featurelines
