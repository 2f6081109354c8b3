// Scanner-like degradations of a sampled CAD surface (issue 12), seeded, and the checks
// that need no ground truth for real scans. Bench-only code.
//
// A scanner does not sample uniformly by area: its density falls with distance, it misses
// what it cannot see, it samples along scan lines, it records stray returns and it adds
// noise. Each class below does one of these to a cloud sampled on a mesh; `mix` does all.
#pragma once

#include "featurelines/pipeline.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace featurelines::bench {

enum class Degradation {
  density,   ///< density falling 8:1 along a fixed oblique direction across the part
  holes,     ///< occlusion holes: the surface inside 6 balls (radius 6% of the diagonal) missing
  stripes,   ///< scan stripes: dense along parallel lines, a gap of ~2 spacings between them
  outliers,  ///< 1% of the points scattered uniformly in the bounding box
  mix,       ///< all of the above, plus Gaussian noise of 0.1% of the diagonal
};

std::vector<Degradation> all_degradations();
const char* degradation_name(Degradation d);

/// A degraded cloud and the part of the truth that it still shows.
struct DegradedCloud {
  std::vector<Vec3> points;
  /// The truth clipped to where the surface is still sampled: a truth piece whose nearest
  /// surface point (outliers excluded) is farther than 3 spacings is removed (holes).
  std::vector<tools::LineSegment> truth;
  double spacing = 0;  ///< sqrt(area / number of surface points)
  std::size_t outlier_count = 0;
};

/// About `size` points on `mesh` degraded as `d`. Deterministic in (mesh, size, d, seed).
DegradedCloud degrade(const tools::TriangleMesh& mesh, const std::vector<tools::LineSegment>& truth,
                      std::size_t size, Degradation d, std::uint64_t seed);

/// Truth-free checks of a line set on a cloud (the real scans).
struct TruthFreeChecks {
  std::size_t line_vertices = 0, line_edges = 0;
  std::size_t open_ends = 0;     ///< vertices of degree 1
  /// Edges longer than 4 local spacings, or passing farther than 2 local spacings from
  /// every point somewhere along them (crossing empty space).
  std::size_t bridges = 0;
  double longest_edge_spacings = 0;  ///< the longest edge in local spacings
  double line_length = 0;            ///< total, in median spacings
  /// Line length within 2 local spacings of a data-border point, in median spacings
  /// (border points: the largest angular gap of the 16 nearest neighbours, projected
  /// into their plane, exceeds 100 degrees).
  double border_length = 0;
  double median_spacing = 0;
};

TruthFreeChecks check_without_truth(const std::vector<Vec3>& points, const LineMesh& lines);

/// A fixed rigid motion: a rotation of 37 degrees about the axis (1, 2, 3) and a
/// translation of three bounding-box diagonals of the cloud it was made for.
struct RigidMotion {
  double rotation[3][3];
  double translation[3];
  Vec3 apply(const Vec3& p) const;
  Vec3 invert(const Vec3& p) const;
};
RigidMotion make_rigid_motion(const std::vector<Vec3>& points);

/// F1 of two line sets against each other (tools::score_lines of `a` against the edges
/// of `b` as truth), at tolerance tau.
double lines_agreement(const LineMesh& a, const LineMesh& b, double tau);

}  // namespace featurelines::bench
