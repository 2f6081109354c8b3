// The parameters of the whole pipeline, one struct with documented defaults.
#pragma once

#include <cstdint>

namespace featurelines {

/// How the normal of each point is estimated (step 1).
enum class NormalEstimation {
  /// The seed paper: PCA of the point and its 1-ring (Delaunay) neighbours. Very local, so
  /// it separates the two sides of a crease sharply, but it is sensitive to noise.
  one_ring_pca,
  /// PCA of the k nearest neighbours: smoother, more robust to noise, blurs the crease.
  knn_pca,
  /// The normals that came with the input (an error if it has none).
  input,
  /// one_ring_pca on clean clouds, knn_pca on noisy ones, decided by the median plane-fit
  /// residual of the k nearest neighbours (estimate_noise_level) against noise_threshold.
  automatic,
};

/// Parameters of step 1, the first-order segmentation.
struct SegmentationParameters {
  /// Number of nearest neighbours from which the 1-ring is triangulated. >= 4.
  int k = 15;
  /// Maximum angle in degrees between the normals of two adjacent points of one segment.
  double alpha_degrees = 8.0;
  /// Maximum angle in degrees between a candidate's normal and the segment's reference
  /// normal (the seed's normal): the segment cannot grow over a sharp edge.
  double beta_degrees = 30.0;
  /// Normal estimation variant.
  NormalEstimation normals = NormalEstimation::automatic;
  /// For NormalEstimation::automatic: above this noise level (plane-fit residual per mean
  /// neighbour distance) the cloud counts as noisy. Measured on the benchmark's clouds:
  /// clean ones <= 0.037 (curved parts included), 0.1% noise of the diagonal >= 0.062.
  double noise_threshold = 0.05;
  /// For NormalEstimation::automatic: above this noise level the normals come from the 2k
  /// nearest neighbours (measured: 0.26-0.38 at 0.5% noise of the diagonal, 0.12-0.17 at
  /// 0.2% but for one split mesh at 0.26).
  double high_noise_threshold = 0.24;
  /// Seed of the generator that picks region-growing seeds (the paper picks them randomly).
  std::uint64_t seed = 1;
  /// Step 1b (ours): where two large segments meet at a crease with no small segment
  /// between them (shallow creases), peel the boundary points into small segments
  /// (peel_boundaries.h). false gives the paper's segmentation.
  bool peel_crease_boundaries = true;
  /// Ours (issue 12, outliers.h): points off the surface, judged from their
  /// neighbourhoods, are set aside before the 1-rings: they are in no one's 1-ring, form
  /// one-point segments of their own that join no graph, and never become line vertices.
  /// false keeps them (the paper).
  bool remove_outliers = true;
  /// The outlier test's factor on the mean neighbour distance against the neighbours'
  /// median of it (OutlierParameters::local_ratio).
  double outlier_ratio = 3.0;
  /// Ours (issue 12): when the k nearest neighbours line up along scan lines (their median
  /// spread ratio, sqrt of the middle over the largest eigenvalue of their covariance, is
  /// below min_spread_ratio; about 0.75 on an even sample, 0.2-0.4 on scan stripes), the
  /// neighbourhoods are taken from 2k nearest neighbours.
  bool adapt_to_scan_lines = true;
  double min_spread_ratio = 0.5;
};

/// Weight of a G_all edge between two small segments in the minimum spanning tree (step 3).
enum class MstWeights {
  /// The paper: 1/distance of the representative points. Keeps the gaps small (section 3).
  reciprocal_distance,
  /// The distance itself: section 3's counter-example (figures 15b and 17), for comparison.
  euclidean_distance,
};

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
  /// Step 7 (ours, not in the paper): move the line vertices onto the crease
  /// (refine_vertices.h), merge the chains that then coincide, break thin cycles, close gaps
  /// by direction (close_gaps.h), join the chains at corners, clean up again; and, in step 5,
  /// repeat the removal of one-edge wrong endings until none is left. false gives the
  /// paper's G_clean.
  bool polish = true;
  /// Step 7: line ends closer than this factor times the median edge length are joined by
  /// direction. 0 disables gap closing.
  double gap_closing_factor = 6.0;
  /// Step 7: line vertices where the two smooth patches around them meet at less than this
  /// angle (degrees, between their normals) are dropped as lying on no sharp crease.
  double min_crease_angle_degrees = 21.0;
  /// Ours (issue 12, data_borders.h): line vertices whose segments lie on the border of
  /// the scanned region (the edge of the view, hole rims, occlusion silhouettes) are no
  /// creases and are dropped. Off by default: measured on the degraded CAD clouds
  /// (bench/results/degradations.md) it also drops crease vertices next to scan stripes
  /// (stripes F1 0.93 -> 0.81) and leaves most border lines of the real scans in place.
  bool drop_border_lines = false;
  /// Ours (issue 12, empty_space.h): at the end of step 7, line edges longer than this
  /// factor times the local sample spacing of their ends are removed (they cross empty
  /// space). 0 keeps every edge. Measured (bench/results): 4 opens loops of the stepped
  /// block and the fandisk, 5 to 8 keep them all; at 8 the clean-suite mean F1 rises
  /// 0.915 -> 0.923, the degraded mean stays 0.93 (at 5 the scan stripes lose 0.04).
  double max_edge_spacings = 8.0;
};

/// All parameters of Algorithm 1.
struct Parameters {
  SegmentationParameters segmentation;
  GraphParameters graph;
  /// Worker threads for the per-point work; 0 means all cores. The result does not
  /// depend on it.
  int threads = 0;
  /// Ours (issue 12): also return the border of the scanned region as lines
  /// (Result::border_lines).
  bool border_lines = false;
};

}  // namespace featurelines
