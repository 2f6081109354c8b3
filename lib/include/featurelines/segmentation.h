// Step 1 of Algorithm 1: first-order segmentation of the point cloud (paper section 2.2).
//
// k nearest neighbours -> 1-ring (Delaunay neighbours in the least-squares plane of the k
// neighbours) -> normal by PCA -> region growing with the thresholds alpha and beta.
#pragma once

#include "featurelines/parameters.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

/// The k nearest neighbours of every point (the point itself excluded), nearest first:
/// list i of the result. Ties are broken by index, so the result is deterministic.
/// \throw InvalidInput if there are fewer than k+1 points.
IndexLists k_nearest_neighbors(const std::vector<Vec3>& points, int k);

/// The 1-ring of every point: its neighbours in the Delaunay triangulation of its k nearest
/// neighbours projected on their least-squares plane (the point itself excluded), sorted by
/// index. The relation is not forced to be symmetric (as in the paper).
IndexLists one_ring_neighborhoods(const std::vector<Vec3>& points,
                                  const IndexLists& k_neighbors);

/// Unit normals, unoriented: PCA (smallest eigenvector of the covariance) of each point
/// together with its neighbours in `neighborhoods` (the 1-ring or the k nearest).
std::vector<Vec3> estimate_normals(const std::vector<Vec3>& points,
                                   const IndexLists& neighborhoods);

/// The noise of the cloud as the median, over every 16th point, of the RMS distance of its k
/// nearest neighbours to their least-squares plane, divided by their mean distance to it.
/// Near 0 on clean samples of smooth or flat parts; about 0.06 at a noise of 0.1% of the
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
  /// Median spread ratio of the k nearest neighbours (1: even; small: scan lines).
  double spread_ratio = 1.0;
  /// The k of the neighbourhoods used (2k on scan lines, see adapt_to_scan_lines).
  int k_used = 0;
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
