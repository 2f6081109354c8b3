// Private to the support target: a 3-vector of doubles for the sampler and the scorer,
// whose sums of float coordinates must not round to float. Each operation is written out
// in one fixed order, so the samples and the scores are the same bit for bit everywhere.
#pragma once

#include "featurelines/types.h"

#include <cmath>

namespace featurelines::tools {

struct Vec3d {
  double x = 0, y = 0, z = 0;
};

inline Vec3d to_d(const Vec3& p) { return {p[0], p[1], p[2]}; }
inline Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// a + t (b - a).
inline Vec3d lerp(const Vec3d& a, const Vec3d& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
}
inline double dot(const Vec3d& a, const Vec3d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }

}  // namespace featurelines::tools
