// The two-scale crease test (crease_test.h): on small clouds whose answer is known.
#include "featurelines/crease_test.h"
#include "featurelines/errors.h"
#include "featurelines/segmentation.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace featurelines;
using featurelines::testing::Random;

namespace {

// A surface given by the profile (x(u), z(u)) swept along y, sampled on a jittered grid
// of spacing 1 in (arc length u, y): u in [-15, 15], y in [-12, 12].
struct Cloud {
  std::vector<Vec3> points;
  std::vector<double> u, y;
};

Cloud sample_profile(const std::function<void(double, double&, double&)>& profile,
                     std::uint64_t seed, double u_min = -15, double u_max = 15) {
  Cloud c;
  Random random(seed);
  for (double y = -12; y <= 12; y += 1)
    for (double u = u_min; u <= u_max; u += 1) {
      const double uj = u + random.uniform(-0.3, 0.3), yj = y + random.uniform(-0.3, 0.3);
      double x, z;
      profile(uj, x, z);
      c.points.emplace_back(float(x), float(yj), float(z));
      c.u.push_back(uj);
      c.y.push_back(yj);
    }
  return c;
}

// Two half-planes meeting along the y axis, the normal turning by `degrees`.
Cloud dihedral(double degrees, std::uint64_t seed = 1) {
  const double a = degrees * M_PI / 180;
  return sample_profile([a](double u, double& x, double& z) {
    x = u < 0 ? u : u * std::cos(a);
    z = u < 0 ? 0 : u * std::sin(a);
  }, seed);
}

// The candidate: the points near the middle of the line u = u0.
CreaseMeasurement measure_at(const Cloud& c, double u0 = 0) {
  const FirstOrderSegmentation step1 = segment_point_cloud(c.points, SegmentationParameters{});
  std::vector<Index> seeds;
  for (std::size_t i = 0; i < c.points.size(); ++i)
    if (std::abs(c.u[i] - u0) < 0.8 && std::abs(c.y[i]) < 1.5) seeds.push_back(Index(i));
  REQUIRE(!seeds.empty());
  CreaseTest test(c.points, step1.normals, step1.one_rings, CreaseTestParameters{});
  const CreaseMeasurement m = test.measure({seeds.data(), seeds.data() + seeds.size()});
  UNSCOPED_INFO("inner " << m.inner_angle_degrees << ", outer " << m.outer_angle_degrees
                         << ", crease " << m.crease_angle_degrees);
  return m;
}

}  // namespace

TEST_CASE("a dihedral is a crease with its angle, at every angle from 25 to 120 degrees") {
  for (double degrees : {25.0, 45.0, 90.0}) {
    INFO("dihedral " << degrees);
    const CreaseMeasurement m = measure_at(dihedral(degrees));
    REQUIRE(m.measured);
    CHECK(m.crease_angle_degrees == Approx(degrees).margin(5));
    // Planes: the angle does not grow with the scale.
    CHECK(std::abs(m.outer_angle_degrees - m.inner_angle_degrees) < 5);
  }
  // Sharper than a right angle, the 1-rings reach across the crease and blend the normals
  // of the points nearest to it: the angle reads low, but far above any threshold.
  const CreaseMeasurement m = measure_at(dihedral(120));
  REQUIRE(m.measured);
  CHECK(m.crease_angle_degrees == Approx(120).margin(25));
  CHECK(std::abs(m.outer_angle_degrees - m.inner_angle_degrees) < 10);
}

TEST_CASE("a candidate on a crease lies on both planes, one beside it does not") {
  const Cloud c = dihedral(90);
  const CreaseMeasurement on = measure_at(c, 0);
  REQUIRE(on.measured);
  CHECK(on.offset_spacings < 0.5);
  // Two spacings beside the crease, on the floor: the wall's plane is two spacings away.
  const CreaseMeasurement beside = measure_at(c, -2);
  REQUIRE(beside.measured);
  CHECK(beside.offset_spacings == Approx(2).margin(0.5));
}

TEST_CASE("a flat plane has no crease") {
  const CreaseMeasurement m = measure_at(dihedral(0));
  REQUIRE(m.measured);
  CHECK(m.crease_angle_degrees < 3);
}

TEST_CASE("a cylinder of radius 3 sample spacings is a bend, not a crease") {
  // Around the whole cylinder (circumference 18.8 spacings).
  const double r = 3;
  Cloud c = sample_profile([r](double u, double& x, double& z) {
    x = r * std::sin(u / r);
    z = r * (1 - std::cos(u / r));
  }, 2, 0, 2 * M_PI * r - 1);
  const CreaseMeasurement m = measure_at(c, M_PI * r);
  REQUIRE(m.measured);
  // Within r the sides already turn by tens of degrees, and twice as much within 2r.
  CHECK(m.inner_angle_degrees > 25);
  CHECK(m.outer_angle_degrees > 1.6 * m.inner_angle_degrees);
  CHECK(m.crease_angle_degrees < 12);
}

TEST_CASE("a fillet rim (a plane meeting a cylinder of radius 6 tangentially) is no crease") {
  const double r = 6;
  Cloud c = sample_profile([r](double u, double& x, double& z) {
    x = u < 0 ? u : r * std::sin(u / r);
    z = u < 0 ? 0 : r * (1 - std::cos(u / r));
  }, 3, -15, 0.5 * M_PI * r);
  const CreaseMeasurement m = measure_at(c, 0);
  REQUIRE(m.measured);
  CHECK(m.crease_angle_degrees < 12);
}

TEST_CASE("a crease between a plane and a cylinder keeps the crease angle, not the bend") {
  // The plane meets a cylinder of radius 8 at 60 degrees.
  const double r = 8, a = 60 * M_PI / 180;
  Cloud c = sample_profile([r, a](double u, double& x, double& z) {
    if (u < 0) {
      x = u;
      z = 0;
    } else {  // the arc starts in direction (cos a, sin a) and bends on
      const double t = a + u / r;
      x = r * (std::sin(t) - std::sin(a));
      z = r * (std::cos(a) - std::cos(t));
    }
  }, 4, -15, 12);
  const CreaseMeasurement m = measure_at(c, 0);
  REQUIRE(m.measured);
  CHECK(m.crease_angle_degrees == Approx(60).margin(7));
}

TEST_CASE("capped at the inner angle, a crease next to a second one keeps its own angle") {
  // A step: the floor turns up by 45 degrees at u = 0 and back to flat at u = 4, inside the
  // outer scale (2r = 6) but outside the inner one (r = 3). The outer fit of the slope side
  // sees the upper flat too and reads less than the inner, so 2 inner - outer overshoots.
  const double a = 45 * M_PI / 180;
  const Cloud c = sample_profile([a](double u, double& x, double& z) {
    const double s = std::min(std::max(u, 0.0), 4.0);
    x = std::min(u, 0.0) + s * std::cos(a) + std::max(u - 4, 0.0);
    z = s * std::sin(a);
  }, 5);
  const FirstOrderSegmentation step1 = segment_point_cloud(c.points, SegmentationParameters{});
  std::vector<Index> seeds;
  for (std::size_t i = 0; i < c.points.size(); ++i)
    if (std::abs(c.u[i]) < 0.8 && std::abs(c.y[i]) < 1.5) seeds.push_back(Index(i));
  REQUIRE(!seeds.empty());
  const IndexRange candidate{seeds.data(), seeds.data() + seeds.size()};
  CreaseTestParameters plain, capped;
  capped.cap_at_inner_angle = true;
  CreaseTest plain_test(c.points, step1.normals, step1.one_rings, plain);
  CreaseTest capped_test(c.points, step1.normals, step1.one_rings, capped);
  const CreaseMeasurement m = plain_test.measure(candidate);
  const CreaseMeasurement k = capped_test.measure(candidate);
  INFO("inner " << m.inner_angle_degrees << ", outer " << m.outer_angle_degrees << ", crease "
                << m.crease_angle_degrees << ", capped " << k.crease_angle_degrees);
  REQUIRE(m.measured);
  REQUIRE(k.measured);
  CHECK(m.outer_angle_degrees < m.inner_angle_degrees - 5);
  CHECK(m.crease_angle_degrees > 45 + 8);
  CHECK(k.crease_angle_degrees == Approx(45).margin(6));
  CHECK(k.crease_angle_degrees == Approx(k.inner_angle_degrees));
  // On a single crease the cap changes nothing.
  const Cloud d = dihedral(45, 6);
  std::vector<Index> s2;
  for (std::size_t i = 0; i < d.points.size(); ++i)
    if (std::abs(d.u[i]) < 0.8 && std::abs(d.y[i]) < 1.5) s2.push_back(Index(i));
  const FirstOrderSegmentation d1 = segment_point_cloud(d.points, SegmentationParameters{});
  CreaseTest d_capped(d.points, d1.normals, d1.one_rings, capped);
  const CreaseMeasurement dk = d_capped.measure({s2.data(), s2.data() + s2.size()});
  REQUIRE(dk.measured);
  CHECK(dk.crease_angle_degrees == Approx(45).margin(5));
}

TEST_CASE("the crease test is deterministic and rejects bad input") {
  const Cloud c = dihedral(45);
  const FirstOrderSegmentation step1 = segment_point_cloud(c.points, SegmentationParameters{});
  CreaseTest test(c.points, step1.normals, step1.one_rings, CreaseTestParameters{});
  const Index seeds[] = {Index(12 * 31 + 15)};
  const CreaseMeasurement a = test.measure({seeds, seeds + 1}), b = test.measure({seeds, seeds + 1});
  CHECK(a.crease_angle_degrees == b.crease_angle_degrees);
  CHECK_FALSE(test.measure({seeds, seeds}).measured);
  CreaseTestParameters bad;
  bad.scale_spacings = 0;
  CHECK_THROWS_AS(CreaseTest(c.points, step1.normals, step1.one_rings, bad), InvalidInput);
  const std::vector<Vec3> fewer(c.points.begin(), c.points.end() - 1);
  CHECK_THROWS_AS(CreaseTest(fewer, step1.normals, step1.one_rings, CreaseTestParameters{}),
                  InvalidInput);
}

// ---------------------------------------------------------------------------------------
// In the pipeline (step 7): creases keep their lines with their angle, bends lose theirs.

#include "featurelines/pipeline.h"
#include "featurelines/tools/evaluation.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

namespace {

double line_length(const LineMesh& lines) {
  double length = 0;
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    length += (lines.point(lines.to_vertex_handle(h)) - lines.point(lines.from_vertex_handle(h))).norm();
  }
  return length;
}

}  // namespace

TEST_CASE("every line vertex carries its crease angle, in the result and on the mesh") {
  const tools::Shape cube = tools::make_cube();
  const auto points = tools::sample_surface(cube.mesh, 8000, 7);
  const Result r = extract_feature_lines(points, Parameters{});
  REQUIRE(r.lines.n_vertices() > 50);
  REQUIRE(r.line_vertex_crease_angle.size() == r.lines.n_vertices());
  OpenMesh::VPropHandleT<float> property;
  REQUIRE(r.lines.get_property_handle(property, kLineCreaseAngleProperty));
  double sum = 0;
  std::size_t shallow = 0;
  for (auto v : r.lines.vertices()) {
    const float a = r.line_vertex_crease_angle[std::size_t(v.idx())];
    CHECK(r.lines.property(property, v) == a);
    CHECK(a >= 0);
    CHECK(a <= 180);
    shallow += a < 21 ? 1 : 0;
    sum += a;
  }
  // Below the threshold at most a few vertices (a gap vertex takes its neighbours' angle,
  // a corner made by close_gaps the mean of its neighbours').
  CHECK(shallow <= r.lines.n_vertices() / 10);
  // The cube's edges are right angles.
  CHECK(sum / r.lines.n_vertices() == Approx(90).margin(12));
}

TEST_CASE("smooth surfaces get no lines, a filleted box only its sharp cap outlines") {
  for (const tools::Shape& shape : {tools::make_torus(), tools::make_smooth_bent_tube()}) {
    INFO(shape.name);
    const auto points = tools::sample_surface(shape.mesh, 12000, 3);
    const Result r = extract_feature_lines(points, Parameters{});
    CHECK(line_length(r.lines) <= 0.05 * tools::bounding_box_diagonal(shape.mesh.vertices));
  }
  const tools::Shape box = tools::make_filleted_box();
  const auto points = tools::sample_surface(box.mesh, 12000, 3);
  const Result r = extract_feature_lines(points, Parameters{});
  const tools::Score s = tools::score_lines(r.lines, tools::sharp_segments(box),
                                            2 * tools::mean_spacing(box.mesh, 12000));
  CHECK(s.precision > 0.95);
  CHECK(s.recall > 0.9);
  // The test off: the single-scale test keeps lines on the fillet rims or the bends.
  Parameters off;
  off.polish.two_scale_crease_test = false;
  const tools::Shape tube = tools::make_smooth_bent_tube();
  const Result before = extract_feature_lines(tools::sample_surface(tube.mesh, 12000, 5, 0.002), off);
  const Result after = extract_feature_lines(tools::sample_surface(tube.mesh, 12000, 5, 0.002), Parameters{});
  CHECK(line_length(after.lines) < 0.2 * line_length(before.lines));
}

TEST_CASE("bad crease-test parameters are refused") {
  const auto points = tools::sample_surface(tools::make_cube().mesh, 2000, 1);
  Parameters p;
  p.polish.crease_test_scale = 0.5;
  CHECK_THROWS_AS(extract_feature_lines(points, p), InvalidInput);
  p.polish.crease_test_scale = 3;
  CHECK_NOTHROW(extract_feature_lines(points, p));
}
