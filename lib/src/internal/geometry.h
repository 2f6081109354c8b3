// Private to the library: the few geometric helpers the stages share, so that every stage
// measures distances and angles the same way (in double, from float coordinates).
#pragma once

#include "featurelines/types.h"

#include <algorithm>
#include <cmath>

namespace featurelines::detail {

constexpr double kPi = 3.14159265358979323846;

/// Degrees to radians.
constexpr double radians(double degrees) { return degrees * kPi / 180.0; }

/// Euclidean distance, computed in double.
inline double distance(const Vec3& a, const Vec3& b) {
  const double dx = double(a[0]) - b[0], dy = double(a[1]) - b[1], dz = double(a[2]) - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// The value angle_between gives when a vector has zero length: not an angle (every angle
/// is in [0, pi]), so a caller must decide what "no direction" means for it.
constexpr double kNoAngle = -1.0;

/// Angle in radians, in [0, pi], between two vectors, computed in double; kNoAngle when
/// one of them has zero (or non-finite) length.
inline double angle_between(const Vec3& u, const Vec3& v) {
  const double ux = u[0], uy = u[1], uz = u[2], vx = v[0], vy = v[1], vz = v[2];
  const double nu = std::sqrt(ux * ux + uy * uy + uz * uz);
  const double nv = std::sqrt(vx * vx + vy * vy + vz * vz);
  if (!(nu > 0.0) || !(nv > 0.0)) return kNoAngle;
  const double c = (ux * vx + uy * vy + uz * vz) / (nu * nv);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace featurelines::detail
