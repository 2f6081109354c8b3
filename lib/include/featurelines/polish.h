// Step 7 (ours, not in the paper): the options of the polishing of the paper's G_clean.
//
// The step's units are refine_vertices.h, clean_up.h (merge_close_vertices,
// break_short_cycles, slide_junctions_to_corners, remove_spikes_at_junctions) and
// close_gaps.h; pipeline.cpp composes them in the order README's "Step 7" describes.
#pragma once

namespace featurelines {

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
  /// normals), 4 with k-nearest normals, 5 with 2k-nearest (the noisiest clouds). A fillet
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

}  // namespace featurelines
