// Normal estimation by PCA (section 2.2): the normal of p is the direction of least spread
// of p together with its neighbourhood (its 1-ring in the paper, after [5]).
#include "featurelines/errors.h"
#include "featurelines/segmentation.h"

#include "internal/index_checks.h"
#include "internal/large_buffers.h"
#include "internal/local_pca.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace featurelines {
namespace {

/// A unit vector perpendicular to the unit vector d, chosen deterministically: d crossed
/// with the coordinate axis least aligned with it.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& d) {
  int least = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(d[j]) < std::abs(d[least])) least = j;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[least] = 1;
  return d.cross(axis).normalized();
}

Vec3 normal_of(const std::vector<Vec3>& points, Index i, IndexRange neighborhood) {
  const Vec3& p = points[i];
  detail::CovarianceAccumulator acc(p);
  acc.add(p);
  for (Index q : neighborhood) acc.add(points[q]);
  const detail::PrincipalAxes axes = detail::principal_axes(acc.covariance());

  Eigen::Vector3d normal;
  if (!(axes.eigenvalue[2] > 0)) {
    // p and its neighbours coincide: there is no direction at all. A fixed axis keeps the
    // result a finite unit vector.
    normal = Eigen::Vector3d::UnitZ();
  } else if (axes.eigenvalue[1] <= detail::kDegenerateEigenvalueRatio * axes.eigenvalue[2]) {
    // Collinear: every direction perpendicular to the line fits equally well; pick one
    // deterministically rather than the solver's arbitrary one.
    normal = perpendicular(axes.axis[2].normalized());
  } else {
    normal = axes.axis[0].normalized();
  }
  normal = detail::canonical_sign(normal);
  return Vec3(float(normal[0]), float(normal[1]), float(normal[2]));
}

}  // namespace

std::vector<Vec3> estimate_normals(const std::vector<Vec3>& points,
                                   const IndexLists& neighborhoods) {
  const std::size_t n = points.size();
  if (neighborhoods.size() != n)
    throw InvalidInput("the neighbourhoods are for " + std::to_string(neighborhoods.size()) +
                       " points but the point cloud has " + std::to_string(n));
  if (!detail::all_below(neighborhoods.items, n))
    for (Index q : neighborhoods.items)
      if (q >= n)
        throw InvalidInput("a neighbourhood refers to point " + std::to_string(q) +
                           " of a cloud of " + std::to_string(n) + " points");

  std::vector<Vec3> normals = detail::large_vector<Vec3>(n, Vec3(0, 0, 0));
  const std::int64_t count = std::int64_t(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i)
    normals[std::size_t(i)] = normal_of(points, Index(i), neighborhoods[std::size_t(i)]);
  return normals;
}

}  // namespace featurelines
