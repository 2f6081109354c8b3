// Points off the surface (see outliers.h).
#include "featurelines/outliers.h"

#include "featurelines/errors.h"

#include "internal/large_buffers.h"
#include "internal/local_pca.h"
#include "internal/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace featurelines {
namespace {
/// Points whose spread is below this factor times the neighbours' lower quartile skip
/// the plane test.
constexpr double kPlaneTestSpread = 1.15;
/// Relative margin of the plane test's bound (see find_outliers), far above the rounding
/// of a dot product in double (1e-16).
constexpr double kBoundMargin = 1e-9;

/// The value std::nth_element would put at `values[kth]`, by insertion into a sorted
/// prefix of kth + 1 values: for the few values of one neighbourhood this is several
/// times cheaper than introselect (it was 5% of a 1M-point run).
float kth_smallest(std::vector<float>& values, std::size_t kth) {
  const std::size_t m = kth + 1;
  for (std::size_t i = 1; i < m; ++i) {
    const float v = values[i];
    std::size_t j = i;
    for (; j > 0 && v < values[j - 1]; --j) values[j] = values[j - 1];
    values[j] = v;
  }
  for (std::size_t i = m; i < values.size(); ++i) {
    const float v = values[i];
    if (!(v < values[m - 1])) continue;
    std::size_t j = m - 1;
    for (; j > 0 && v < values[j - 1]; --j) values[j] = values[j - 1];
    values[j] = v;
  }
  return values[kth];
}

/// The same value, the M-th smallest of spread[j] over the list, for small M (the lower
/// quartile of k = 15 neighbours is the 4th): every value passes through the M smallest
/// so far, kept sorted in registers by min and max, without a branch (which values
/// enter is unpredictable).
template <std::size_t M>
float mth_smallest(const std::vector<float>& spread, IndexRange list) {
  float lowest[M];
  for (std::size_t j = 0; j < M; ++j) lowest[j] = std::numeric_limits<float>::infinity();
  for (Index q : list) {
    float v = spread[q];
    for (std::size_t j = 0; j < M; ++j) {
      const float low = std::min(lowest[j], v);
      v = std::max(lowest[j], v);
      lowest[j] = low;
    }
  }
  return lowest[M - 1];
}

/// The lower quartile of spread over the list: the value at index size / 4 in sorted
/// order.
float lower_quartile(const std::vector<float>& spread, IndexRange list,
                     std::vector<float>& scratch) {
  switch (list.size() / 4) {
    case 0: return mth_smallest<1>(spread, list);
    case 1: return mth_smallest<2>(spread, list);
    case 2: return mth_smallest<3>(spread, list);
    case 3: return mth_smallest<4>(spread, list);
    case 4: return mth_smallest<5>(spread, list);
    case 5: return mth_smallest<6>(spread, list);
    case 6: return mth_smallest<7>(spread, list);
    case 7: return mth_smallest<8>(spread, list);
    default: break;
  }
  scratch.clear();
  for (Index q : list) scratch.push_back(spread[q]);
  return kth_smallest(scratch, scratch.size() / 4);
}
}  // namespace

std::vector<char> find_outliers(const std::vector<Vec3>& points, const IndexLists& k_neighbors,
                                const OutlierParameters& parameters) {
  const std::size_t n = points.size();
  if (k_neighbors.size() != n)
    throw InvalidInput("find_outliers: one neighbour list per point is needed");
  if (!(parameters.local_ratio > 1) || !(parameters.global_ratio > 1))
    throw InvalidInput("the outlier ratios must be > 1");
  // Mean neighbour distance of every point: the local sample spacing it sees.
  std::vector<float> spread = detail::large_vector<float>(n, 0.0f);
  const std::int64_t count = std::int64_t(n);
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t i = 0; i < count; ++i) {
    const IndexRange nb = k_neighbors[std::size_t(i)];
    double sum = 0;
    for (Index j : nb) sum += (points[j] - points[std::size_t(i)]).norm();
    spread[std::size_t(i)] = nb.empty() ? 0.0f : float(sum / double(nb.size()));
  }
  // The cloud's median spread from every 16th point (order-independent: the same points).
  std::vector<float> sample;
  for (std::size_t i = 0; i < n; i += 16) sample.push_back(spread[i]);
  std::nth_element(sample.begin(), sample.begin() + sample.size() / 2, sample.end());
  const double global = sample.empty() ? 0.0 : double(sample[sample.size() / 2]);

  std::vector<char> outlier = detail::large_vector<char>(n, 0);
#pragma omp parallel if (count > detail::parallel_minimum())
  {
    std::vector<float> around;
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      const IndexRange nb = k_neighbors[std::size_t(i)];
      if (nb.empty()) continue;
      // The lower quartile: a stray point with a few surface points among its neighbours
      // compares itself with them, not with other stray points.
      const double local = lower_quartile(spread, nb, around);
      const double s = spread[std::size_t(i)];
      if (s > parameters.local_ratio * local || s > parameters.global_ratio * global) {
        outlier[std::size_t(i)] = 1;
        continue;
      }
      // Near the surface but off it: far from the plane its neighbours fit. (A crease or
      // corner point lies on the edge of its neighbours' plane fit, well within this.)
      // A point 1.2 spacings above the surface sees its neighbours farther than they see
      // theirs; the plane fit (the costly part) runs only where that shows.
      if (s <= kPlaneTestSpread * local) continue;
      const Vec3& p = points[std::size_t(i)];
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (Index j : nb)
        for (int d = 0; d < 3; ++d) centroid[d] += double(points[j][d]) - double(p[d]);
      centroid /= double(nb.size());
      // The distance to the plane is at most the distance to the centroid, which lies in
      // the plane: within the limit (with a margin far above rounding) no fit is needed.
      const double limit = parameters.plane_ratio * local;
      if (centroid.norm() < (1 - kBoundMargin) * limit) continue;
      detail::CovarianceAccumulator acc(p);
      for (Index j : nb) acc.add(points[j]);
      const detail::PrincipalAxes axes = detail::principal_axes(acc.covariance());
      outlier[std::size_t(i)] = std::abs(axes.axis[0].dot(centroid)) > limit;
    }
  }
  return outlier;
}

IndexLists without_outliers(const IndexLists& lists, const std::vector<char>& outlier) {
  const std::size_t n = lists.size();
  if (outlier.size() != n) throw InvalidInput("without_outliers: one flag per list is needed");
  for (Index q : lists.items)
    if (q >= n)
      throw InvalidInput("a neighbour list refers to point " + std::to_string(q) +
                         " of a cloud of " + std::to_string(n) + " points");
  IndexLists out;
  out.offsets = detail::large_vector<Index>(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    Index kept = 0;
    if (!outlier[i])
      for (Index q : lists[i]) kept += outlier[q] ? 0 : 1;
    out.offsets[i + 1] = out.offsets[i] + kept;
  }
  out.items = detail::large_vector<Index>(out.offsets[n]);
  const std::int64_t count = std::int64_t(n);
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t i = 0; i < count; ++i) {
    if (outlier[std::size_t(i)]) continue;
    Index* o = out.items.data() + out.offsets[std::size_t(i)];
    for (Index q : lists[std::size_t(i)])
      if (!outlier[q]) *o++ = q;
  }
  return out;
}

}  // namespace featurelines
