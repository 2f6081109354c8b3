// Step 3 of Algorithm 1: G_pruned_mst, the pruned minimum spanning tree of G_all
// (paper sections 2.4 and 3).
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/segment_graph.h"

namespace featurelines {

/// Weight of a G_all edge between two small segments in the minimum spanning tree (step 3).
enum class MstWeights {
  /// The paper: 1/distance of the representative points. Keeps the gaps small (section 3).
  reciprocal_distance,
  /// The distance itself: section 3's counter-example (figures 15b and 17), for comparison.
  euclidean_distance,
};

/// Prim's minimum spanning tree (forest, if G_all is not connected) of G_all, with weight
/// 1/distance between the representative points of two small segments, and a weight larger
/// than all of those on every edge touching a large segment. Then the large segments and
/// their edges are removed; every small segment stays, isolated or not.
/// \throw InvalidInput if g_all is inconsistent (array lengths, unsorted or asymmetric
///        neighbour lists).
FeatureGraph pruned_minimum_spanning_tree(const SegmentGraph& g_all);

/// The same with a choice of small-small weights (section 3 compares the two). The
/// one-argument form is `weights == MstWeights::reciprocal_distance`.
FeatureGraph pruned_minimum_spanning_tree(const SegmentGraph& g_all, MstWeights weights);

}  // namespace featurelines
