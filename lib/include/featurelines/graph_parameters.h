// The options of steps 2 to 6 of Algorithm 1, the steps on the graph of segments.
//
// One struct for the five steps, because two of its numbers feed several of them: the
// small/large threshold (steps 2 and 3) and LONG_BRANCH (steps 4, 5 and 6).
#pragma once

#include "featurelines/pruned_mst.h"

namespace featurelines {

/// Parameters of steps 2 to 6, on the graph of segments.
struct GraphParameters {
  /// Segments with fewer points than this are small (feature candidates). 0 means the
  /// paper's heuristic: the mean size of all segments.
  int large_segment_size = 0;
  /// How many steps through neighbouring small segments the search for a small segment's
  /// large neighbours may take (the paper searches "recursively" and leaves the depth open).
  int large_neighbor_search_depth = 2;
  /// LONG_BRANCH of Algorithms 2 and 3: branches shorter than this (in edges) are short.
  int long_branch = 5;
  /// Step 6: connected components with fewer vertices than this are removed as noise.
  int min_component_size = 5;
  /// Step 3: weights between small segments. Default: the paper's reciprocal distance.
  MstWeights mst_weights = MstWeights::reciprocal_distance;
  /// Step 5 guard against the long wrong edges of section 2.6.2: an edge grown or connected
  /// longer than this factor times the median edge length of the graph entering grow and
  /// connect is refused. 0 means no limit (the paper's rule). Measured on the quality
  /// benchmark: without it, grow and connect joins the two rims of every cylinder.
  double max_new_edge_factor = 3.0;
};

}  // namespace featurelines
