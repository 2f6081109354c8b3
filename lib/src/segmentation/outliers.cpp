// Points off the surface (see outliers.h).
#include "featurelines/outliers.h"

#include "featurelines/errors.h"

#include "internal/large_buffers.h"
#include "internal/local_pca.h"
#include "internal/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace featurelines {
namespace {
/// Points whose spread is below this factor times the neighbours' lower quartile skip
/// the plane test.
constexpr double kPlaneTestSpread = 1.15;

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
      around.clear();
      for (Index j : nb) around.push_back(spread[j]);
      // The lower quartile: a stray point with a few surface points among its neighbours
      // compares itself with them, not with other stray points.
      const double local = kth_smallest(around, around.size() / 4);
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
      detail::CovarianceAccumulator acc(p);
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (Index j : nb) {
        acc.add(points[j]);
        for (int d = 0; d < 3; ++d) centroid[d] += double(points[j][d]) - double(p[d]);
      }
      centroid /= double(nb.size());
      const detail::PrincipalAxes axes = detail::principal_axes(acc.covariance());
      outlier[std::size_t(i)] = std::abs(axes.axis[0].dot(centroid)) > parameters.plane_ratio * local;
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
