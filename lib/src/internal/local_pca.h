// Private to the library: principal component analysis of a small point set, shared by the
// 1-ring (its least-squares plane) and the normal estimation.
#pragma once

#include "featurelines/types.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace featurelines::detail {

/// Sums of a point set relative to an origin (the query point), in double precision: the
/// offsets are small, so the covariance does not suffer from cancellation far from (0,0,0).
class CovarianceAccumulator {
 public:
  explicit CovarianceAccumulator(const Vec3& origin)
      : ox_(origin[0]), oy_(origin[1]), oz_(origin[2]) {}

  void add(const Vec3& q) {
    const double x = double(q[0]) - ox_, y = double(q[1]) - oy_, z = double(q[2]) - oz_;
    sx_ += x;
    sy_ += y;
    sz_ += z;
    sxx_ += x * x;
    sxy_ += x * y;
    sxz_ += x * z;
    syy_ += y * y;
    syz_ += y * z;
    szz_ += z * z;
    ++count_;
  }

  /// The covariance matrix (divided by the count; a positive scale does not change PCA).
  Eigen::Matrix3d covariance() const {
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    if (count_ == 0) return c;
    const double inv = 1.0 / count_;
    const double mx = sx_ * inv, my = sy_ * inv, mz = sz_ * inv;
    c(0, 0) = sxx_ * inv - mx * mx;
    c(0, 1) = c(1, 0) = sxy_ * inv - mx * my;
    c(0, 2) = c(2, 0) = sxz_ * inv - mx * mz;
    c(1, 1) = syy_ * inv - my * my;
    c(1, 2) = c(2, 1) = syz_ * inv - my * mz;
    c(2, 2) = szz_ * inv - mz * mz;
    return c;
  }

 private:
  double ox_, oy_, oz_;
  double sx_ = 0, sy_ = 0, sz_ = 0;
  double sxx_ = 0, sxy_ = 0, sxz_ = 0, syy_ = 0, syz_ = 0, szz_ = 0;
  int count_ = 0;
};

/// Eigen-decomposition of a covariance matrix, eigenvalues ascending: axis[0] is the normal
/// of the least-squares plane, axis[2] the direction of largest spread.
struct PrincipalAxes {
  Eigen::Vector3d axis[3];
  double eigenvalue[3];
};

inline PrincipalAxes principal_axes(const Eigen::Matrix3d& covariance) {
  // The closed-form 3x3 solver: no iteration, so it is fast and its cost does not depend
  // on the data. A zero matrix gives the identity as eigenvectors (deterministic).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  PrincipalAxes result;
  for (int j = 0; j < 3; ++j) {
    result.axis[j] = solver.eigenvectors().col(j);
    result.eigenvalue[j] = solver.eigenvalues()(j);
  }
  return result;
}

/// How evenly a point set spreads in its plane, from the covariance's eigenvalues
/// (ascending): sqrt(middle / largest), near 1 for an even disc, near 0 for points along one
/// line (a scan line); -1 where the set has no spread.
inline double spread_ratio(double middle, double largest) {
  return largest > 0 ? std::sqrt(std::max(0.0, middle) / largest) : -1.0;
}

/// Relative tolerance on eigenvalues: below it a spread counts as none (the point set is
/// collinear when the middle eigenvalue is this small next to the largest). Variances, so
/// it is 1e-5 in units of length.
constexpr double kDegenerateEigenvalueRatio = 1e-10;

/// Makes an unoriented unit direction deterministic: its largest-magnitude component is
/// made positive (the first of equal ones). More stable under noise than "first non-zero".
inline Eigen::Vector3d canonical_sign(Eigen::Vector3d v) {
  int largest = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(v[j]) > std::abs(v[largest])) largest = j;
  if (v[largest] < 0) v = -v;
  return v;
}

}  // namespace featurelines::detail
