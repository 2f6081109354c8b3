// Step 1 of Algorithm 1: first-order segmentation of the point cloud (paper section 2.2).
//
// k nearest neighbours -> 1-ring (Delaunay neighbours in the least-squares plane of the k
// neighbours) -> normal by PCA -> region growing with the thresholds alpha and beta.
#pragma once

#include "featurelines/types.h"

#include <cstdint>
#include <vector>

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
  /// one_ring_pca on clean clouds, knn_pca on noisy ones, decided by the lower-quartile
  /// plane-fit residual of the k nearest neighbours (estimate_noise_level) against
  /// noise_threshold.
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
  /// For NormalEstimation::automatic: above this noise level (estimate_noise_level) the
  /// cloud counts as noisy. Measured on the benchmark's clouds: clean ones <= 0.029 (curved
  /// and detailed parts included, but for a coarse fillet mesh at 0.18), 0.1% noise of the
  /// diagonal >= 0.052.
  double noise_threshold = 0.04;
  /// For NormalEstimation::automatic: above this noise level the normals come from the 2k
  /// nearest neighbours (measured: >= 0.22 at 0.5% noise of the diagonal, 0.10-0.20 at 0.2%
  /// but for two ABC parts whose spacing is coarse for their size at 0.27-0.30).
  double high_noise_threshold = 0.21;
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
  /// See adapt_to_scan_lines.
  double min_spread_ratio = 0.5;
};

/// The k nearest neighbours of every point (the point itself excluded), nearest first:
/// list i of the result. Ties are broken by index, so the result is deterministic.
/// \throw InvalidInput if there are fewer than k+1 points.
IndexLists k_nearest_neighbors(const std::vector<Vec3>& points, int k);

/// Ours (issue 12): neighbourhoods that span the surface on scan lines. A point whose
/// neighbours all lie along one line (their spread ratio below 0.15: the gap to the next
/// scan line is wider than their extent) keeps its nearest half and takes the other half
/// from the nearest points off that line (beyond 3 RMS widths of it), balanced between its
/// two sides; every other list is returned unchanged. Points flagged in `excluded`
/// (outliers) are never taken and keep their lists. Each list keeps its length.
IndexLists neighbors_across_scan_lines(const std::vector<Vec3>& points,
                                       const IndexLists& k_neighbors,
                                       const std::vector<char>* excluded = nullptr);

/// The 1-ring of every point: its neighbours in the Delaunay triangulation of its k nearest
/// neighbours projected on their least-squares plane (the point itself excluded), sorted by
/// index. The relation is not forced to be symmetric (as in the paper).
IndexLists one_ring_neighborhoods(const std::vector<Vec3>& points,
                                  const IndexLists& k_neighbors);

/// Unit normals, unoriented: PCA (smallest eigenvector of the covariance) of each point
/// together with its neighbours in `neighborhoods` (the 1-ring or the k nearest).
std::vector<Vec3> estimate_normals(const std::vector<Vec3>& points,
                                   const IndexLists& neighborhoods);

/// Per point: the local sample spacing, the mean distance to its 1-ring neighbours
/// (0 for a point without a 1-ring: an outlier set aside).
std::vector<double> point_spacing(const std::vector<Vec3>& points, const IndexLists& one_rings);

/// The noise of the cloud as the lower quartile, over every 16th point, of the RMS distance
/// of its k nearest neighbours to their least-squares plane, divided by their mean distance
/// to it. Near 0 on clean samples of smooth, flat or finely detailed parts (the quartile,
/// not the median: detail smaller than a neighbourhood, such as a thread, raises the
/// residual of the neighbourhoods on it); about 0.05-0.09 at a noise of 0.1% of the
/// bounding-box diagonal (20k points).
double estimate_noise_level(const std::vector<Vec3>& points, const IndexLists& k_neighbors);

/// The result of the region growing: every point belongs to exactly one segment.
struct Segmentation {
  std::vector<Index> segment_of_point;  ///< segment id of each point, 0..segment_count-1
  std::vector<Index> segment_size;      ///< number of points of each segment
  std::size_t segment_count() const { return segment_size.size(); }
};

/// Breadth-first region growing over the 1-ring adjacency. A neighbour q of a point p of
/// the current segment joins it when angle(n_p, n_q) <= alpha and angle(n_q, n_ref) <=
/// beta, normals compared without orientation. Seeds are picked at random (seeded).
Segmentation grow_regions(const IndexLists& one_rings, const std::vector<Vec3>& normals,
                          const SegmentationParameters& parameters);

/// Everything step 1 produces.
struct FirstOrderSegmentation {
  IndexLists one_rings;
  std::vector<Vec3> normals;
  NormalEstimation normals_used = NormalEstimation::one_ring_pca;  ///< automatic resolved
  double noise_level = 0;  ///< estimate_noise_level (computed for automatic only)
  int normals_neighbors = 0;  ///< neighbours of the k-nearest PCA normals, if used
  /// Per input point, 1 if set aside as an outlier (empty when remove_outliers is off).
  /// An outlier has an empty 1-ring and a one-point segment of its own.
  std::vector<char> is_outlier;
  std::size_t outlier_count = 0;
  /// Per input point, 1 if it lies on the hull of its k nearest neighbours projected into
  /// their plane (its Voronoi cell in the 1-ring construction is unbounded): a point on
  /// the border of the sampled region (data_borders.h). Outliers are never on it.
  std::vector<char> on_hull;
  /// Per input point, point_spacing() of its 1-ring (what the later steps measure lengths
  /// in, empty_space.h), computed here where the 1-rings lie in a cache-friendly order.
  std::vector<double> point_spacing;
  /// Median spread ratio of the k nearest neighbours (1: even; small: scan lines).
  double spread_ratio = 1.0;
  /// The k of the neighbourhoods used (2k on scan lines, see adapt_to_scan_lines).
  int k_used = 0;
  /// The points whose neighbourhood lay along one scan line and was completed across it
  /// (neighbors_across_scan_lines; adapt_to_scan_lines).
  std::size_t across_scan_line_count = 0;
  Segmentation segmentation;
};

/// Runs step 1 whole.
/// \throw InvalidInput on too few points, non-finite coordinates or bad parameters.
/// `input_normals` is used only with NormalEstimation::input (then it must have one
/// normal per point). `progress`, if given, is called before each part (k nearest
/// neighbours, 1-rings, normals, region growing) with the fraction of step 1 done.
/// \throw Cancelled when progress returns false.
FirstOrderSegmentation segment_point_cloud(const std::vector<Vec3>& points,
                                           const SegmentationParameters& parameters,
                                           const std::vector<Vec3>* input_normals = nullptr,
                                           const Progress& progress = {});

}  // namespace featurelines
