// Step 4 of Algorithm 1: G_pruned_branches, Algorithm 2 of the paper (section 2.5).
#pragma once

#include "featurelines/feature_graph.h"

namespace featurelines {

/// Depth of the branch that leaves `from` through its neighbour `first`: the number of
/// edges of the longest simple path from `from` that starts with that edge, without coming
/// back through `from` (capped at `cap` to bound the work). Exact on a tree and whenever
/// the simple paths up to `cap` edges are few (always for small caps); on a branch with
/// so many cycles that they are not, a simple path found in linear time (a lower bound).
/// \throw InvalidInput if cap < 1; std::logic_error if (from, first) is not an edge.
int branch_depth(const FeatureGraph& graph, Index from, Index first, int cap);

/// Algorithm 2: at every vertex with more than two incident edges, removes the short
/// branches (depth < long_branch) when at least two branches are long; when exactly one is
/// long and at least two are short, keeps only the deepest short one. Edges are removed,
/// vertices stay (they become isolated vertices for the grow step). Vertices are visited
/// once, in increasing index order, with depths measured on the graph as the earlier
/// removals left it. \throw InvalidInput if long_branch < 1.
FeatureGraph prune_short_branches(FeatureGraph graph, int long_branch);

}  // namespace featurelines
