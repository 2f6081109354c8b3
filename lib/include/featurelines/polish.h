// Step 7 (ours, not in the paper): the polishing of the paper's G_clean, one call (polish)
// that composes its items in the order README's "Step 7" describes. Item 1 is
// refine_vertices.h, item 4 close_gaps.h, the long-edge checks empty_space.h and the border
// lines data_borders.h; the graph items 2, 3, 5 (with 5b, the junctions at the corners),
// 6 and 8 (the ends joined after the last split) are declared here.
#pragma once

#include "featurelines/clean_up.h"
#include "featurelines/crease_test.h"
#include "featurelines/feature_graph.h"
#include "featurelines/segment_graph.h"
#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

struct DataBorder;

/// Parameters of step 7. Lengths are factors of the median edge length of the line graph
/// at that point, so that nothing depends on the scale of the cloud.
struct PolishParameters {
  /// Step 7 on. false gives the paper's G_clean (and switches repeat_short_ending_removal
  /// off with it, so that the output is the paper's exactly).
  bool enabled = true;
  /// Step 7, item 0, which runs inside step 5 (only with `enabled`): Algorithm 3 is one pass
  /// in index order, so a removal can leave a one-edge tail that folds back where a vertex
  /// was already passed, and grow and connect would grow from it backwards. Further passes
  /// with LONG_BRANCH `short_ending_long_branch` follow until none removes an edge.
  bool repeat_short_ending_removal = true;
  /// LONG_BRANCH of those passes: 2 removes tails of one edge only.
  int short_ending_long_branch = 2;
  /// Item 2: line vertices closer than this factor times the median edge merge (chains
  /// that run along one crease then coincide); below 1, so consecutive vertices of one
  /// chain do not merge.
  double merge_radius_factor = 0.75;
  /// Item 3: the longest cycle (in edges) that break_short_cycles may break.
  int max_short_cycle_edges = 12;
  /// Item 4: line ends closer than this factor times the median edge length are joined by
  /// direction. 0 disables gap closing.
  double gap_closing_factor = 6.0;
  /// Item 4: before the joins of an end to another line, the vertices at a line's end
  /// within this factor times the median edge of another line's edge are cut back (near a
  /// corner a chain's last vertices can take the next crease's place, pointing along it).
  /// 0 = none.
  double doubled_tail_factor = 0.5;
  /// Item 5b: a junction moves to the point where its chains' lines meet, if that is at
  /// most this factor times the median edge away; when one moved, vertices then closer
  /// than junction_line_tolerance median edges merge. 0 = never (and no merge).
  double junction_shift_factor = 2.5;
  /// Item 5b: a chain's line is used only if its vertices lie within this factor times the
  /// median edge of it, and the lines must pass the meeting point as close (straight
  /// creases of clean samples; bent or noisy chains leave their junction where it is).
  double junction_line_tolerance = 0.1;
  /// Item 8, after the last split of long edges: an end within this factor times the
  /// median edge of a vertex more than max(max_short_cycle_edges, 2) edges away in the
  /// graph is joined to it where no new edge is longer than the end's own
  /// (join_ends_to_nearby_vertices), then step 6 runs again. 0 = never.
  double end_join_factor = 1.5;
  /// Item 6: a degree-2 vertex near a junction whose two edges meet at less than this angle
  /// (degrees) is a spike and goes.
  double max_spike_angle_degrees = 60.0;
  /// Item 1, ours (issue 11): a vertex stays only where the surface has a crease, a jump of
  /// the normal, not where it bends smoothly: the two sides are fitted within r and 2r, and
  /// the angle extrapolated to scale 0 (crease_test.h) must reach min_crease_angle_degrees.
  /// A bend of radius R turns by about r/R and twice that within 2r: its extrapolated angle
  /// is 0. false gives the single-scale test alone.
  bool two_scale_crease_test = true;
  /// The inner scale r of the crease test in local sample spacings (2r is the outer); 0
  /// means automatic, following the normals' neighbourhood: 2 on clean clouds (1-ring
  /// normals), 3 with k-nearest normals (then the crease angle is capped at the inner
  /// angle: CreaseTestParameters::cap_at_inner_angle), 5 with 2k-nearest (the noisiest
  /// clouds), 4 with input normals. A fillet
  /// whose arc is shorter than about 2r looks like a crease; creases closer than about 2r
  /// to each other disturb the outer fit.
  double crease_test_scale = 0;
  /// Ours (issue 12, empty_space.h): after grow and connect, after the gap closing and at
  /// the end of step 7, a line edge longer than this many local spacings (half the 1-ring
  /// spacing of its finer end, about the spacing by area on scan lines) is probed against
  /// the cloud: over empty space it is removed, over the surface it is split at the end
  /// (no output edge is longer). 0 keeps every edge.
  double max_edge_spacings = 4.0;
  /// Ours (issue 12, data_borders.h): line vertices whose segments lie on the border of
  /// the scanned region (the edge of the view, hole rims, occlusion silhouettes) are no
  /// creases and are dropped. Off by default: measured on the degraded CAD clouds
  /// (bench/results/degradations.md) it still drops crease vertices where scan stripes end
  /// at a crease (cube stripes F1 0.95 -> 0.88, fandisk 0.88 -> 0.75) and leaves most border
  /// lines of the real scans in place (Kinect 38% -> 34% of the line length near the border).
  bool drop_border_lines = false;
};

/// Ours: merges vertices closer than `radius` (greedily, in index order, each cluster
/// around its first vertex, so clusters never chain along a line), at the mean of their
/// positions; edges follow their ends and collapse where both ends merge. Two chains of
/// segments that run along one crease become one. Merged slots are removed from the graph.
FeatureGraph merge_close_vertices(FeatureGraph graph, double radius);

/// Ours: breaks the spurious cycles left where two parallel chains of segments were joined
/// along one crease. Longest edges first: an edge is removed when it closes a cycle of at
/// most `max_cycle_edges` edges that has at most 4 edges or is thin (isoperimetric quotient
/// below 0.1). Round cycles, such as the rim of a small hole, stay.
FeatureGraph break_short_cycles(FeatureGraph graph, int max_cycle_edges);

/// Ours: removes the spikes near junctions. Where three creases meet, the chain of one may
/// reach the corner through vertices that lie on another crease: the line runs out along
/// that crease and folds back, and the corner's loop is broken for the crease it skipped.
/// A vertex of degree 2 whose two edges meet at less than `max_angle_degrees`, within two
/// edges of a junction (degree >= 3), is removed and its neighbours joined; passes in index
/// order repeat while one removes a vertex (the neighbour may become a spike). A true sharp
/// corner where only two creases meet is not near a junction and stays.
FeatureGraph remove_spikes_at_junctions(FeatureGraph graph, double max_angle_degrees);

/// Ours: slides the junctions into the corners. At a junction of degree 3, two neighbours
/// continue each other (the most opposite directions) and the third is a chain attached
/// there; when that chain's vertex is nearer to one of the two than to the junction, the
/// chain was attached short of the corner: its edge moves to that neighbour, and again from
/// there while it gets shorter. Every move shortens an edge, so it ends.
FeatureGraph slide_junctions_to_corners(FeatureGraph graph);

/// Ours: places the junctions at the corners. Near a corner the junction of three
/// creases' chains often sits a spacing or two along one of them, so the loop of the face
/// that crease does not bound runs through it. For each junction (degree >= 3) a line is
/// fitted to each chain's vertices 2 to 6 from it (at least three of them; a chain back
/// to the junction itself stops there); chains not straight within `line_tolerance`, or
/// shorter than it, are left out. When at least two lines remain, fix a point (at least
/// as well as two lines 30 degrees apart) and all pass within `line_tolerance` of their
/// least-squares meeting point, the junction moves there if that is at most `max_shift`
/// away. Only positions change; `moved`, if given, receives the number of junctions moved.
FeatureGraph place_junctions_at_corners(FeatureGraph graph, double max_shift,
                                        double line_tolerance, std::size_t* moved = nullptr);

/// Ours: joins the line ends left open to the vertex beside them. For each end (degree 1
/// on entry, in index order) the nearest vertex within `radius` that is more than
/// `min_hops` edges (at least 2) away in the graph is its target. No vertex moves, and no
/// new edge is longer than the end's own edge (which the length checks passed; a bound on
/// the new edges, not the checks themselves): if the target is no farther from the end's
/// neighbour than the end is, the end is removed and its neighbour joined to the target
/// (an end vertex beside the other line, or past it, is trimmed back to it); else, if the
/// target lies within that length of the end, the end is joined to it; else the end stays
/// open. Non-finite positions are never targets. `joined`, if given, receives how many
/// ends were joined.
FeatureGraph join_ends_to_nearby_vertices(FeatureGraph graph, double radius, int min_hops,
                                          std::size_t* joined = nullptr);

/// What step 7 reads besides the graph and its options: the cloud, step 1's results, G_all,
/// the sample spacings (empty_space.h), and the options of the earlier steps it reuses.
struct PolishContext {
  const std::vector<Vec3>& points;
  const FirstOrderSegmentation& step1;
  const SegmentGraph& g_all;
  const std::vector<double>& point_spacing;    ///< per point (point_spacing())
  const std::vector<double>& segment_spacing;  ///< per segment (segment_spacing())
  /// The crease angle the user asks for (Parameters::min_crease_angle_degrees).
  double min_crease_angle_degrees = 0;
  /// The crease test with its scale resolved (PolishParameters::crease_test_scale).
  CreaseTestParameters crease_test;
  /// Step 6, which step 7 runs again after the items that leave short branches.
  CleanUpParameters clean_up;
  /// The data border, needed with PolishParameters::drop_border_lines only.
  const DataBorder* border = nullptr;
  /// RefinementParameters::crease_test_decides, resolved with the scale: off where step 1's
  /// normals average more than k neighbours (the noisiest clouds).
  bool crease_test_decides = true;
};

/// What step 7 measured besides the graph.
struct PolishReport {
  /// The two-scale crease angle per vertex slot, degrees (crease_test.h; NaN where none
  /// was measured).
  std::vector<float> crease_angles;
  /// Line vertices dropped as on the data border (PolishParameters::drop_border_lines).
  std::size_t border_vertex_count = 0;
};

/// Step 7 on G_clean (its positions the representative points of the segments on input;
/// the items move them and add vertices at positions of their own): items 1 to 7, the
/// long-edge check at the end, item 8 and, when asked, the removal of the border vertices,
/// each followed by step 6 where it can leave short branches. Requires `parameters.enabled`.
FeatureGraph polish(FeatureGraph graph, const PolishContext& context,
                    const PolishParameters& parameters, PolishReport& report);

}  // namespace featurelines
