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
  /// With large_segment_size 0: true is the paper's heuristic as it stands, the mean size
  /// of all segments (section 2.4); false (ours) caps it at half the size of the segment
  /// holding the median point (automatic_large_segment_size), for exact normals.
  bool plain_mean_segment_size = false;
  /// How many steps through neighbouring small segments the search for a small segment's
  /// large neighbours may take (the paper searches "recursively" and leaves the depth open).
  int large_neighbor_search_depth = 2;
  /// The paper's reading of that search (section 2.6.4, "found by recursively searching the
  /// neighboring segments"; figure 14: s, touching only small segments, finds n1 and n2
  /// through them, i2 inside one large segment finds only it): a small segment adjacent to
  /// a large one keeps its adjacent large segments, and the search goes one step further
  /// only while it has found none (still at most large_neighbor_search_depth steps). false
  /// (ours): every large segment within the depth. Measured on the rocker arm at 30,132
  /// points: 1.2 large neighbours per small segment with it (depth 20), 2.7 without (depth
  /// 2); Table 1 of the paper has 1.6.
  bool nearest_large_neighbors = false;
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
