// Invariance (issue 12): the lines of a rigidly moved cloud are the moved lines of the cloud.
// An exact motion (axes permuted and mirrored: every coordinate keeps its bits) must give
// the same segmentation and the same lines (up to the rounding of sums taken in another
// axis order), whatever the Morton order and the grid cells make of it; a general rotation and translation rounds every coordinate,
// which may flip a decision taken exactly at a threshold, so it is scored at F1 >= 0.99
// (tolerance 2 mean spacings) against the lines of the unmoved cloud, both directions.
#include "featurelines/io.h"
#include "featurelines/pipeline.h"
#include "featurelines/tools/evaluation.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace featurelines;
using namespace featurelines::tools;

namespace {

constexpr std::size_t kPoints = 12000;
constexpr std::uint64_t kSeed = 2005;

/// q = R p + t in double, rounded to float (as a rotated file would hold it).
struct RigidMotion {
  double r[3][3];
  double t[3];
  Vec3 apply(const Vec3& p) const {
    Vec3 q;
    for (int i = 0; i < 3; ++i)
      q[i] = float(r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2] + t[i]);
    return q;
  }
  Vec3 invert(const Vec3& q) const {
    const double d[3] = {q[0] - t[0], q[1] - t[1], q[2] - t[2]};
    Vec3 p;
    for (int i = 0; i < 3; ++i) p[i] = float(r[0][i] * d[0] + r[1][i] * d[1] + r[2][i] * d[2]);
    return p;
  }
};

/// Rotation by `degrees` about the axis (ax, ay, az), then translation by t.
RigidMotion rotation(double degrees, double ax, double ay, double az, std::array<double, 3> t) {
  const double n = std::sqrt(ax * ax + ay * ay + az * az), x = ax / n, y = ay / n, z = az / n;
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  return {{{c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s},
           {y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s},
           {z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)}},
          {t[0], t[1], t[2]}};
}

std::vector<Vec3> moved(const std::vector<Vec3>& points, const RigidMotion& m) {
  std::vector<Vec3> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = m.apply(points[i]);
  return out;
}

std::vector<LineSegment> segments_of(const LineMesh& lines) {
  std::vector<LineSegment> s;
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    s.push_back({lines.point(lines.from_vertex_handle(h)), lines.point(lines.to_vertex_handle(h))});
  }
  return s;
}

/// F1 of the lines of the moved cloud, moved back, against those of the cloud: the smaller
/// of the two directions (each set scored as the other's truth).
double agreement(const std::vector<Vec3>& cloud, const RigidMotion& m, double tau) {
  const Result a = extract_feature_lines(cloud, Parameters{});
  Result b = extract_feature_lines(moved(cloud, m), Parameters{});
  for (auto v : b.lines.vertices()) b.lines.set_point(v, m.invert(b.lines.point(v)));
  REQUIRE(a.lines.n_edges() > 0);
  const double ab = score_lines(a.lines, segments_of(b.lines), tau).f1;
  const double ba = score_lines(b.lines, segments_of(a.lines), tau).f1;
  INFO("vertices " << a.lines.n_vertices() << " unmoved, " << b.lines.n_vertices() << " moved");
  return std::min(ab, ba);
}

/// The cloud turned by (x, y, z) -> (-z, x, -y): a rotation, exact in float, that changes
/// the Morton order, the grid cells and the order of every coordinate sum. Same
/// segmentation point for point (the segment ids follow the input order), same lines up to
/// the rounding of sums taken in another axis order (the corner solves): every moved-back
/// vertex within 1e-5 diagonals of one of the unmoved ones.
void check_exact_motion(const std::vector<Vec3>& cloud) {
  std::vector<Vec3> turned(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    turned[i] = Vec3(-cloud[i][2], cloud[i][0], -cloud[i][1]);
  const Result a = extract_feature_lines(cloud, Parameters{});
  Result b = extract_feature_lines(turned, Parameters{});
  for (auto v : b.lines.vertices()) {
    const Vec3 q = b.lines.point(v);
    b.lines.set_point(v, Vec3(q[1], -q[2], -q[0]));
  }
  REQUIRE(a.lines.n_edges() > 0);
  CHECK(a.lines.n_vertices() == b.lines.n_vertices());
  CHECK(a.lines.n_edges() == b.lines.n_edges());
  const double diagonal = bounding_box_diagonal(cloud);
  double worst = 0;
  for (auto v : b.lines.vertices()) {
    double nearest = INFINITY;
    for (auto w : a.lines.vertices())
      nearest = std::min(nearest, double((b.lines.point(v) - a.lines.point(w)).norm()));
    worst = std::max(worst, nearest);
  }
  INFO("farthest vertex " << worst / diagonal << " diagonals from the unmoved lines");
  CHECK(a.segment_of_point == b.segment_of_point);
  CHECK(worst <= 1e-5 * diagonal);
}

}  // namespace

TEST_CASE("invariance: axes permuted and mirrored (an exact motion) give the same lines") {
  const Shape shape = make_stepped_block();
  check_exact_motion(sample_surface(shape.mesh, kPoints, kSeed));
}

TEST_CASE("invariance: the Kinect scan, axes permuted and mirrored, gives the same lines") {
  const std::string path = FEATURELINES_DATA_DIR "/kinect_boxes_mosd_test5.ply";
  if (!std::filesystem::exists(path)) {
    WARN("skipped: " << path << " is missing");
    return;
  }
  check_exact_motion(read_point_cloud(path).points);
}

TEST_CASE("invariance: a rotated and translated stepped block matches the unmoved lines") {
  const Shape shape = make_stepped_block();
  const std::vector<Vec3> cloud = sample_surface(shape.mesh, kPoints, kSeed);
  const double tau = 2 * mean_spacing(shape.mesh, kPoints);
  const double diagonal = bounding_box_diagonal(cloud);
  const double f1 = agreement(cloud, rotation(37, 1, 2, 3, {1.8 * diagonal, -1.44 * diagonal,
                                                            1.92 * diagonal}), tau);
  INFO("F1 " << f1 << " (limit 0.99)");
  CHECK(f1 >= 0.99);
}

TEST_CASE("invariance: a rotated fandisk far from the origin matches the unmoved lines") {
  const std::string path = FEATURELINES_DATA_DIR "/fandisk_pmp.off";
  if (!std::filesystem::exists(path)) {
    WARN("skipped: " << path << " is missing");
    return;
  }
  const TriangleMesh mesh = read_triangle_mesh(path);
  const std::vector<Vec3> cloud = sample_surface(mesh, kPoints, kSeed);
  const double tau = 2 * mean_spacing(mesh, kPoints);
  // 30 diagonals away the coordinates keep 6e-4 of a spacing. (Farther out the float
  // input itself loses the shape: at 300 diagonals they keep 0.005 spacings only, and the
  // 1-ring normals near the creases turn by a few tenths of a degree: F1 0.98.)
  const double diagonal = bounding_box_diagonal(cloud);
  const double f1 =
      agreement(cloud, rotation(-113, 3, -1, 2, {30 * diagonal, -20 * diagonal, 10 * diagonal}), tau);
  INFO("F1 " << f1 << " (limit 0.99)");
  CHECK(f1 >= 0.99);
}
