// Step 6 of Algorithm 1: G_clean (paper section 2.7).
#pragma once

#include "featurelines/feature_graph.h"

#include <vector>

namespace featurelines {

/// Parameters of step 6 (from GraphParameters of the same names).
struct CleanUpParameters {
  /// Connected components with fewer vertices than this are removed as noise. >= 0.
  int min_component_size = 5;
  /// LONG_BRANCH of the second pruning (Algorithm 2). >= 1.
  int long_branch = 5;
};

/// Removes connected components with fewer than `min_component_size` vertices, then prunes
/// short branches again (Algorithm 2) and drops the vertices this leaves isolated.
FeatureGraph clean_up(FeatureGraph graph, const CleanUpParameters& parameters);

}  // namespace featurelines

namespace featurelines {

/// Ours: merges vertices closer than `radius` (greedily, in index order, each cluster
/// around its first vertex, so clusters never chain along a line), at the mean of their
/// positions; edges follow their ends and collapse where both ends merge. Two chains of
/// segments that run along one crease become one. Merged slots are removed from the graph.
FeatureGraph merge_close_vertices(FeatureGraph graph, std::vector<Vec3>& positions,
                                  double radius);

/// Ours: breaks the spurious cycles left where two parallel chains of segments were joined
/// along one crease. Longest edges first: an edge is removed when it closes a cycle of at
/// most `max_cycle_edges` edges that has at most 4 edges or is thin (isoperimetric quotient
/// below 0.1). Round cycles, such as the rim of a small hole, stay.
FeatureGraph break_short_cycles(FeatureGraph graph, const std::vector<Vec3>& positions,
                                int max_cycle_edges);

/// Ours: removes the spikes near junctions. Where three creases meet, the chain of one may
/// reach the corner through vertices that lie on another crease: the line runs out along
/// that crease and folds back, and the corner's loop is broken for the crease it skipped.
/// A vertex of degree 2 whose two edges meet at less than `max_angle_degrees`, within two
/// edges of a junction (degree >= 3), is removed and its neighbours joined; passes in index
/// order repeat while one removes a vertex (the neighbour may become a spike). A true sharp
/// corner where only two creases meet is not near a junction and stays.
FeatureGraph remove_spikes_at_junctions(FeatureGraph graph, const std::vector<Vec3>& positions,
                                        double max_angle_degrees);

/// Ours: slides the junctions into the corners. At a junction of degree 3, two neighbours
/// continue each other (the most opposite directions) and the third is a chain attached
/// there; when that chain's vertex is nearer to one of the two than to the junction, the
/// chain was attached short of the corner: its edge moves to that neighbour, and again from
/// there while it gets shorter. Every move shortens an edge, so it ends.
FeatureGraph slide_junctions_to_corners(FeatureGraph graph, const std::vector<Vec3>& positions);

}  // namespace featurelines
