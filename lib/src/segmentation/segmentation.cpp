// Step 1 of Algorithm 1 as one call: validation, then k nearest neighbours, 1-ring,
// normals and region growing.
#include "featurelines/segmentation.h"

#include "featurelines/errors.h"
#include "featurelines/outliers.h"

#include "internal/angle_checks.h"
#include "internal/large_buffers.h"
#include "internal/local_pca.h"
#include "internal/parallel.h"
#include "internal/spatial_order.h"
#include "segmentation/cloud_checks.h"
#include "segmentation/ranked.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

namespace featurelines {
namespace {

void check_parameters(const SegmentationParameters& parameters) {
  if (parameters.k < 4)
    throw InvalidInput("k = " + std::to_string(parameters.k) +
                       " nearest neighbours are too few; the 1-ring needs k >= 4");
  detail::check_threshold_angle(parameters.alpha_degrees, "alpha");
  detail::check_threshold_angle(parameters.beta_degrees, "beta");
}

/// Whether the cloud has a surface at all: two dimensions of spread beyond the rounding of
/// its coordinates. Decided without reference to the scale or the offset: the PCA runs on
/// the points centred and divided by the bounding-box size (in double, so that squares of
/// coordinates near 1e30 cannot overflow nor those near 1e-40 underflow), and the spread
/// across the principal axis is compared with the float resolution of the coordinates,
/// not with the spread along it: exactly collinear points are off their line by rounding
/// only, while two patches a million sizes apart still have a real width.
void check_spread(const std::vector<Vec3>& points) {
  double lo[3], hi[3], largest = 0;
  for (int d = 0; d < 3; ++d) lo[d] = hi[d] = points[0][d];
  for (const Vec3& p : points)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], double(p[d]));
      hi[d] = std::max(hi[d], double(p[d]));
      largest = std::max(largest, std::abs(double(p[d])));
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(extent > 0)) throw InvalidInput("all points of the cloud coincide");
  const double centre[3] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const auto normalised = [&](const Vec3& p, int d) { return (double(p[d]) - centre[d]) / extent; };
  // Two passes (mean, then the deviations), so the small eigenvalues carry no cancellation.
  double mean[3] = {0, 0, 0};
  for (const Vec3& p : points)
    for (int d = 0; d < 3; ++d) mean[d] += normalised(p, d);
  for (double& m : mean) m /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d v(normalised(p, 0) - mean[0], normalised(p, 1) - mean[1],
                            normalised(p, 2) - mean[2]);
    covariance += v * v.transpose();
  }
  covariance /= double(points.size());
  // The iterative solver: accurate to 1e-16 of the largest eigenvalue, where the closed
  // form loses the small ones next to a large one (1e-8 on a line).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance, Eigen::EigenvaluesOnly);
  const double middle_spread = std::sqrt(std::max(0.0, eigen.eigenvalues()[1]));
  // Rounding to float moves a coordinate by at most half a unit in the last place, h at
  // the largest magnitude: the points of an exact line scatter around it with an RMS of
  // at most h / sqrt(3) across it. Patches of a real surface are wider.
  const double half_ulp = largest >= 0x1.0p-126 ? std::ldexp(1.0, std::ilogb(largest) - 24)
                                                : 0x1.0p-150;
  if (middle_spread <= 0.75 * half_ulp / extent)
    throw InvalidInput("the points are collinear: a line has no surface to segment");
}

void check_points(const std::vector<Vec3>& points, int k) {
  if (points.empty()) throw InvalidInput("the point cloud is empty");
  if (points.size() < std::size_t(k) + 1)
    throw InvalidInput("the point cloud has " + std::to_string(points.size()) +
                       " points; at least k+1 = " + std::to_string(std::size_t(k) + 1) +
                       " are needed");
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(points[i][d]))
        throw InvalidInput("point " + std::to_string(i) + " has a non-finite coordinate");
  check_spread(points);
}

std::vector<Vec3> checked_input_normals(const std::vector<Vec3>* input_normals,
                                        std::size_t point_count) {
  if (input_normals == nullptr)
    throw InvalidInput("normal estimation 'input' was chosen but no normals were given");
  if (input_normals->size() != point_count)
    throw InvalidInput("there are " + std::to_string(input_normals->size()) +
                       " input normals for " + std::to_string(point_count) + " points");
  std::vector<Vec3> normals(*input_normals);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Vec3& n = normals[i];
    const double length = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] +
                                    double(n[2]) * n[2]);
    if (!std::isfinite(length) || !(length > 0))
      throw InvalidInput("input normal " + std::to_string(i) + " is zero or not finite");
    // The region growing compares cosines: it needs unit vectors.
    normals[i] = Vec3(float(n[0] / length), float(n[1] / length), float(n[2] / length));
  }
  return normals;
}

}  // namespace

void detail::check_segmentation_input(const std::vector<Vec3>& points,
                                      const SegmentationParameters& parameters) {
  check_parameters(parameters);
  check_points(points, parameters.k);
}

namespace {

/// Every 16th point is sampled: the median is stable long before, and the estimate stays
/// a small part of step 1.
constexpr std::size_t kNoiseSampleStride = 16;

/// The shape of one sample point's neighbourhood, from the PCA of the point and its
/// neighbours; a negative value where it has none.
struct SampleShape {
  /// RMS distance to the plane over the mean neighbour distance (estimate_noise_level).
  double residual = -1;
  /// sqrt(middle / largest eigenvalue): near 1 for an even disc, near 0 for neighbours
  /// along one scan line (adapt_to_scan_lines).
  double spread_ratio = -1;
};

SampleShape shape_of(const std::vector<Vec3>& points, Index i, IndexRange neighbors) {
  SampleShape shape;
  if (neighbors.empty()) return shape;
  detail::CovarianceAccumulator accumulator(points[i]);
  accumulator.add(points[i]);
  double distance = 0;
  for (Index j : neighbors) {
    accumulator.add(points[j]);
    distance += (points[j] - points[i]).norm();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(accumulator.covariance(), Eigen::EigenvaluesOnly);
  const double mean_distance = distance / double(neighbors.size());
  if (distance != 0)
    shape.residual = std::sqrt(std::max(0.0, eigen.eigenvalues()[0])) / mean_distance;
  if (neighbors.size() >= 3)
    shape.spread_ratio = detail::spread_ratio(eigen.eigenvalues()[1], eigen.eigenvalues()[2]);
  return shape;
}

/// The quantile q (0.5: the median) of the values >= 0 (`none` if there is none).
double quantile_of_known(std::vector<double>& values, double q, double none) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return v < 0; }),
               values.end());
  if (values.empty()) return none;
  auto at = values.begin() + std::ptrdiff_t(double(values.size() - 1) * q + 0.5);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

/// The noise level is the lower quartile of the residuals, not their median: where a
/// neighbourhood spans a thread, a thin wall or a small radius, the residual measures that
/// shape, and on detailed parts such neighbourhoods are half of them (clean ABC 49 and
/// 7681: median 0.21-0.23, lower quartile 0.02-0.03; pure noise: quartile / median
/// 0.81-0.85).
constexpr double kNoiseQuantile = 0.25;

struct CloudShape {
  double noise_level = 0;   ///< lower-quartile residual (0 without any)
  double spread_ratio = 1;  ///< median spread ratio (1 without any)
};

/// The shape of the cloud from its sample points (input indices 0, 16, 32, ...), read where
/// the points are stored: input point i at position[i] (null: the identity). The values
/// do not depend on the storage order nor on the thread count.
CloudShape cloud_shape(const std::vector<Vec3>& points, const IndexLists& k_neighbors,
                        const Index* position) {
  const std::size_t samples = (points.size() + kNoiseSampleStride - 1) / kNoiseSampleStride;
  std::vector<double> residual(samples), ratio(samples);
#pragma omp parallel for schedule(static) if (std::int64_t(samples) > detail::parallel_minimum() / 16)
  for (std::int64_t s = 0; s < std::int64_t(samples); ++s) {
    const std::size_t input = std::size_t(s) * kNoiseSampleStride;
    const Index at = position ? position[input] : Index(input);
    const SampleShape shape = shape_of(points, at, k_neighbors[at]);
    residual[std::size_t(s)] = shape.residual;
    ratio[std::size_t(s)] = shape.spread_ratio;
  }
  CloudShape cloud;
  cloud.noise_level = quantile_of_known(residual, kNoiseQuantile, 0.0);
  cloud.spread_ratio = quantile_of_known(ratio, 0.5, 1.0);
  return cloud;
}

/// The values of the points in storage order (position s holds input point order[s]).
template <class T>
std::vector<T> to_storage_order(const std::vector<T>& in_input_order,
                                const std::vector<Index>& order) {
  std::vector<T> stored;
  detail::reserve_large(stored, order.size());
  stored.resize(order.size());
  const std::int64_t count = std::int64_t(order.size());
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t s = 0; s < count; ++s)
    stored[std::size_t(s)] = in_input_order[order[std::size_t(s)]];
  return stored;
}

/// Back to the input order: read in storage order and written where they go (the reads
/// stay sequential and the scattered writes do not wait on each other).
template <class T>
std::vector<T> to_input_order(const std::vector<T>& stored, const std::vector<Index>& order) {
  std::vector<T> in_input_order;
  detail::reserve_large(in_input_order, order.size());
  in_input_order.resize(order.size());
  const std::int64_t count = std::int64_t(order.size());
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t s = 0; s < count; ++s)
    in_input_order[order[std::size_t(s)]] = stored[std::size_t(s)];
  return in_input_order;
}

}  // namespace

double estimate_noise_level(const std::vector<Vec3>& points, const IndexLists& k_neighbors) {
  if (k_neighbors.size() != points.size())
    throw InvalidInput("estimate_noise_level: one neighbour list per point is needed");
  return cloud_shape(points, k_neighbors, nullptr).noise_level;
}

std::vector<double> point_spacing(const std::vector<Vec3>& points, const IndexLists& one_rings) {
  const std::size_t n = points.size();
  if (one_rings.size() != n) throw InvalidInput("point_spacing: one 1-ring per point is needed");
  std::vector<double> spacing = detail::large_vector<double>(n, 0.0);
  const std::int64_t count = std::int64_t(n);
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t j = 0; j < count; ++j) {
    const std::size_t i = std::size_t(j);
    const IndexRange ring = one_rings[i];
    if (ring.empty()) continue;
    double d = 0;
    for (Index q : ring) d += (points[q] - points[i]).norm();
    spacing[i] = d / double(ring.size());
  }
  return spacing;
}

FirstOrderSegmentation segment_point_cloud(const std::vector<Vec3>& points,
                                           const SegmentationParameters& parameters,
                                           const std::vector<Vec3>* input_normals,
                                           const Progress& progress) {
  // The fractions are the parts' shares of the time on a million points (bench/speed.cpp).
  const auto report = [&progress](double fraction, const char* part) {
    if (progress && !progress(fraction, part)) throw Cancelled();
  };
  detail::check_segmentation_input(points, parameters);
  FirstOrderSegmentation result;
  // Checked before the expensive part, so a bad call fails at once.
  if (parameters.normals == NormalEstimation::input)
    result.normals = checked_input_normals(input_normals, points.size());

  // The per-point work runs on the points in Morton order (neighbours close in memory:
  // on millions of points about 1.5x faster), ties and list orders decided by the input
  // indices (the rank), so the 1-rings and normals mapped back are exactly those of the
  // input order. The region growing then runs in the input order, as before.
  const std::size_t n = points.size();
  std::vector<Index> order = detail::morton_order(points);  // position -> input index
  if (order.size() != n) {
    order.resize(n);
    std::iota(order.begin(), order.end(), Index(0));
  }
  std::vector<Vec3> sorted = to_storage_order(points, order);
  const std::int64_t count = std::int64_t(n);
  std::vector<Index> position = detail::large_vector<Index>(n);  // input index -> position
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t i = 0; i < count; ++i) position[order[std::size_t(i)]] = Index(i);

  IndexLists sorted_rings;
  std::vector<Vec3> sorted_normals;
  {
    report(0.05, "k nearest neighbours");
    IndexLists k_neighbors =
        detail::k_nearest_neighbors_ranked(sorted, parameters.k, order.data());
    // The noise level and the spread ratio come from the same sample neighbourhoods.
    const CloudShape shape = cloud_shape(sorted, k_neighbors, position.data());
    result.spread_ratio = shape.spread_ratio;
    bool lists_changed = false;  // the noise level is measured on the lists as changed here
    result.k_used = parameters.k;
    if (parameters.adapt_to_scan_lines && result.spread_ratio < parameters.min_spread_ratio) {
      // Ours: on scan stripes the k nearest neighbours line up along one line, their plane
      // (and the 1-ring triangulated in it) is undetermined across it; twice as many reach
      // the next lines (measured: degradations.md, stripes).
      result.k_used = 2 * parameters.k;
      if (points.size() > std::size_t(result.k_used)) {
        k_neighbors = detail::k_nearest_neighbors_ranked(sorted, result.k_used, order.data());
        lists_changed = true;
      } else {
        result.k_used = parameters.k;
      }
    }
    std::vector<char> sorted_outlier;
    if (parameters.remove_outliers) {
      // Ours: the points off the surface leave every neighbourhood before the 1-rings.
      OutlierParameters outliers;
      outliers.local_ratio = parameters.outlier_ratio;
      sorted_outlier = find_outliers(sorted, k_neighbors, outliers);
      for (char o : sorted_outlier) result.outlier_count += o ? 1 : 0;
      if (result.outlier_count > 0) {
        k_neighbors = without_outliers(k_neighbors, sorted_outlier);
        lists_changed = true;
      }
      result.is_outlier = to_input_order(sorted_outlier, order);
    }
    // The noise as the nearest neighbours see it (before they are completed across scan
    // lines: the points of the next line are farther and would dilute it).
    if (parameters.normals == NormalEstimation::automatic)
      result.noise_level = lists_changed
                               ? cloud_shape(sorted, k_neighbors, position.data()).noise_level
                               : shape.noise_level;
    if (parameters.adapt_to_scan_lines) {
      // Ours: where the neighbours are one scan line, half of them come from the next ones.
      result.across_scan_line_count = detail::complete_across_scan_lines(
          sorted, k_neighbors, order.data(), sorted_outlier.empty() ? nullptr : &sorted_outlier);
    }
    report(0.40, "1-rings");
    std::vector<char> sorted_hull;
    sorted_rings = detail::one_ring_neighborhoods_ranked(sorted, k_neighbors, order.data(), &sorted_hull);
    result.on_hull = to_input_order(sorted_hull, order);
    report(0.70, "normals");
    result.normals_used = parameters.normals;
    if (parameters.normals == NormalEstimation::automatic) {
      // 1-ring normals separate the sides of a crease best but follow every noisy point;
      // the k nearest neighbours average the noise out (measured: bench/results/quality.md).
      // The estimate of the input order (the same sample points, the same list order),
      // read in storage order.
      result.normals_used = result.noise_level > parameters.noise_threshold
                                ? NormalEstimation::knn_pca
                                : NormalEstimation::one_ring_pca;
    }
    switch (result.normals_used) {
      case NormalEstimation::one_ring_pca:
        sorted_normals = estimate_normals(sorted, sorted_rings);
        break;
      case NormalEstimation::knn_pca:
        if (parameters.normals == NormalEstimation::automatic &&
            result.noise_level > parameters.high_noise_threshold) {
          // Very noisy: k neighbours do not average enough of it out; twice as many do
          // (measured at 0.5% noise: mean F1 0.60 with k, 0.85 with 2k).
          // At most all the other points (a cloud of fewer than 2k+1 points).
          result.normals_neighbors =
              int(std::min<std::int64_t>(2 * std::int64_t(result.k_used), std::int64_t(n) - 1));
          IndexLists wide =
              detail::k_nearest_neighbors_ranked(sorted, result.normals_neighbors, order.data());
          if (result.outlier_count > 0) wide = without_outliers(wide, sorted_outlier);
          if (parameters.adapt_to_scan_lines)
            detail::complete_across_scan_lines(
                sorted, wide, order.data(), sorted_outlier.empty() ? nullptr : &sorted_outlier);
          sorted_normals = estimate_normals(sorted, wide);
        } else {
          result.normals_neighbors = result.k_used;
          sorted_normals = estimate_normals(sorted, k_neighbors);
        }
        break;
      case NormalEstimation::input:
      case NormalEstimation::automatic:
        break;
      default:
        throw InvalidInput("unknown normal estimation variant " +
                           std::to_string(int(parameters.normals)));
    }
  }
  // In storage order the 1-rings' points are near each other in memory.
  result.point_spacing = to_input_order(point_spacing(sorted, sorted_rings), order);
  std::vector<Vec3>().swap(sorted);

  // Back to the input order: list of input point i = the list at position[i], entries
  // mapped to input indices (their order, by input index, is kept). The lists are read in
  // storage order and written where they go: the reads stay sequential and the scattered
  // writes do not wait on each other, where reading at position[i] chained two misses.
  IndexLists& rings = result.one_rings;
  rings.offsets = detail::large_vector<Index>(n + 1, 0);
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t s = 0; s < count; ++s)
    rings.offsets[std::size_t(order[std::size_t(s)]) + 1] =
        Index(sorted_rings[std::size_t(s)].size());
  for (std::size_t i = 0; i < n; ++i) rings.offsets[i + 1] += rings.offsets[i];
  detail::reserve_large(rings.items, sorted_rings.items.size());
  rings.items.resize(sorted_rings.items.size());
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t s = 0; s < count; ++s) {
    Index* out = rings.items.data() + rings.offsets[order[std::size_t(s)]];
    for (Index q : sorted_rings[std::size_t(s)]) *out++ = order[q];
  }
  // The growing runs in storage order too (its rows, seeds and queue follow the input
  // order, see grow_regions_ranked), on normals in storage order.
  if (result.normals_used == NormalEstimation::input) {
    sorted_normals = to_storage_order(result.normals, order);
  } else {
    result.normals = to_input_order(sorted_normals, order);
  }
  report(0.80, "region growing");
  Segmentation grown = detail::grow_regions_ranked(sorted_rings, sorted_normals, parameters,
                                                   order.data(), position.data());
  result.segmentation.segment_size = std::move(grown.segment_size);
  result.segmentation.segment_of_point = to_input_order(grown.segment_of_point, order);
  return result;
}

}  // namespace featurelines
