// Step 7, item 4 (ours, not in the paper; see polish.h): closing the gaps that grow and
// connect leaves.
//
// Grow and connect only crosses a gap through isolated small segments that share large
// neighbours. Near corners and along curved rims the lines often stop a few segments short
// of each other, so the loops stay open. This step joins line ends by their direction:
// two ends that face each other are joined directly, two ends whose rays meet are joined
// through a new corner vertex at the meeting point, and an end whose ray hits another
// line is joined to it (a T-junction, as where a third crease meets a corner). Before
// that last join, a tail of a few vertices lying on another line (a chain's end that took
// the next crease's place near a corner, pointing along it) is cut back, so the end it
// leaves can join the other line there.
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

struct GapClosingParameters {
  /// Largest gap to close, absolute length. 0 disables the step.
  double max_gap = 0.0;
  /// Largest angle in degrees between an end's direction and the way to its partner.
  double max_angle_degrees = 40.0;
  /// Number of edges back from an end over which its direction is measured.
  int direction_edges = 3;
  /// Between the joins of end pairs and the joins of ends to other lines, the vertices at
  /// a line's end (at most direction_edges + 1) that lie within this distance of another
  /// line's edge, running along it, are cut back (absolute length; 0 = none).
  double doubled_tail_radius = 0.0;
};

/// Closes gaps between line ends (vertices of degree 1). New corner vertices are appended
/// to the graph with their positions (FeatureGraph::add_slot). Candidates are applied
/// greedily by increasing length, so the result is deterministic.
FeatureGraph close_gaps(FeatureGraph graph, const GapClosingParameters& parameters);

/// Median length of the graph's edges (0 if it has none): the scale of the gaps.
double median_edge_length(const FeatureGraph& graph);

}  // namespace featurelines
