// Step 5 of Algorithm 1: G_grown, removal of wrong endings (Algorithm 3) and the grow and
// connect algorithm (paper section 2.6).
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/segment_graph.h"

#include <vector>

namespace featurelines {

/// Algorithm 3 (figure 13): at every vertex with exactly two incident edges, removes short
/// side branches that point away, and one of two depth-1 edges that make a sharp angle.
///
/// Reading of figure 13 (not in the text): p has exactly two incident edges, towards a and
/// b. The side through b is a tail e_0..e_{n-1} when it is a chain p = v_0, v_1 = b, ...,
/// v_n = w of vertices of degree 2 ending at an endpoint w, with n < long_branch, and the
/// other side is deeper than n (so it is the line). eps is the angle at p between its two
/// edges, angle(a - p, b - p); eta is the angle between the line's incoming direction
/// p - a and the tail's direction w - p. eps < 90 degrees and eta >= 90 degrees mean the
/// tail folds back: its edges are removed (its vertices stay isolated). A right-angled
/// corner (eps = 90) is kept. Second rule: if both neighbours of p are endpoints and eps <
/// 90 degrees, the longer of the two edges is removed (on equal lengths the one to the
/// larger index). Vertices are treated in increasing index order on the current graph.
/// \throw InvalidInput if long_branch < 1.
FeatureGraph remove_wrong_endings(FeatureGraph graph, int long_branch);

/// Grows endpoints (degree 1) to isolated vertices (cases 1 and 2 of 2.6.1) and connects
/// endpoints (cases 1 and 2 of 2.6.2), alternating until nothing changes, choosing among
/// candidates by the angle criterion; then removes the vertices that are still isolated.
/// `large_neighbors` is G_large_neighbors (find_large_neighbors), `graph` has one slot per
/// segment of g_all.
/// \throw InvalidInput if g_all is inconsistent; std::logic_error if the graph has not one
/// slot per segment.
FeatureGraph grow_and_connect(FeatureGraph graph, const SegmentGraph& g_all,
                              const IndexLists& large_neighbors);

/// The same with the guard GraphParameters::max_new_edge_factor: a grown or connected edge
/// longer than `max_new_edge_factor` times the median edge length of the input graph is
/// refused. 0 means no limit (the three-argument form).
/// \throw InvalidInput if max_new_edge_factor is negative or not finite.
FeatureGraph grow_and_connect(FeatureGraph graph, const SegmentGraph& g_all,
                              const IndexLists& large_neighbors, double max_new_edge_factor);

}  // namespace featurelines
