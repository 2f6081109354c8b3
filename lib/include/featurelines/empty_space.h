// Ours, at the end of step 7 (issue 12): no line edge may cross empty space. Grow and
// connect and the gap closing measure their limits in median edge lengths of the whole
// graph; where the density varies, or across a hole or between two objects of a scan, an
// edge that is short by that measure can still jump many local sample spacings.
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

/// Per segment: the local sample spacing, the mean distance of its points to their 1-ring
/// neighbours (points without a 1-ring, the outliers, do not count).
std::vector<double> segment_spacing(const std::vector<Vec3>& points, const IndexLists& one_rings,
                                    const Segmentation& segmentation);

/// Removes every edge longer than `factor` times the larger local spacing of its two ends
/// (a vertex that is no segment, a corner made by close_gaps, takes the largest spacing
/// of its neighbours). Returns the number of edges removed.
std::size_t remove_long_edges(FeatureGraph& graph, const std::vector<Vec3>& positions,
                              const std::vector<double>& spacing, double factor);

}  // namespace featurelines
