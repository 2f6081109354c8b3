// The test and benchmark tools: meshes, sharp edges, sampling, shapes and the scorer.
#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/tools/evaluation.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace featurelines;
using namespace featurelines::tools;

namespace {

const std::string data_dir = FEATURELINES_DATA_DIR;

double distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Brute force: the closest of the interior projection and the three edges.
  auto seg = [](const Vec3& q, const Vec3& u, const Vec3& v) {
    const Vec3 d = v - u;
    const float t = std::clamp(((q - u) | d) / std::max((d | d), 1e-30f), 0.0f, 1.0f);
    return (q - (u + t * d)).norm();
  };
  const Vec3 n = ((b - a) % (c - a)).normalized();
  const Vec3 proj = p - ((p - a) | n) * n;
  const bool inside = (((b - a) % (proj - a)) | n) >= 0 && (((c - b) % (proj - b)) | n) >= 0 &&
                      (((a - c) % (proj - c)) | n) >= 0;
  double best = std::min({seg(p, a, b), seg(p, b, c), seg(p, c, a)});
  if (inside) best = std::min(best, double(std::abs((p - a) | n)));
  return best;
}

double length_of(const std::vector<LineSegment>& segments) {
  double total = 0;
  for (const auto& s : segments) total += (s.b - s.a).norm();
  return total;
}

/// A line mesh from polylines (closed ones repeat their first point: the repeat reuses the
/// first vertex).
LineMesh line_mesh(const std::vector<std::vector<Vec3>>& curves, Vec3 shift = Vec3(0, 0, 0)) {
  LineMesh lines;
  for (const auto& curve : curves) {
    const bool closed = curve.size() > 2 && curve.front() == curve.back();
    const std::size_t n = closed ? curve.size() - 1 : curve.size();
    std::vector<LineMesh::VertexHandle> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(lines.add_vertex(curve[i] + shift));
    for (std::size_t i = 1; i < n; ++i) lines.new_edge(v[i - 1], v[i]);
    if (closed) lines.new_edge(v[n - 1], v[0]);
  }
  return lines;
}

/// A closed polygonal circle in the plane z.
std::vector<Vec3> circle(float radius, float z, int n) {
  std::vector<Vec3> c;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * (i % n) / n;
    c.emplace_back(radius * float(std::cos(a)), radius * float(std::sin(a)), z);
  }
  return c;
}

}  // namespace

TEST_CASE("tools: area and sharp edges of the cube") {
  const Shape cube = make_cube();
  CHECK(surface_area(cube.mesh) == Approx(6.0).epsilon(1e-9));
  CHECK(bounding_box_diagonal(cube.mesh.vertices) == Approx(std::sqrt(3.0)));
  const auto sharp = sharp_edges_by_dihedral(cube.mesh, 30.0);
  CHECK(sharp.size() == 12);
  CHECK(length_of(sharp) == Approx(12.0));
  // No edge is sharper than 90 degrees.
  CHECK(sharp_edges_by_dihedral(cube.mesh, 91.0).empty());
  // The shape's own truth is the same 12 edges.
  CHECK(sharp_segments(cube).size() == 12);
  CHECK(length_of(sharp_segments(cube)) == Approx(12.0));
  CHECK(surface_area(make_cube(2.0).mesh) == Approx(24.0));
}

TEST_CASE("tools: sharp edges of the chamfered cube and the shared CAD meshes") {
  const TriangleMesh chamfer = read_triangle_mesh(data_dir + "/chamfer_cube_pmp.off");
  CHECK(chamfer.vertices.size() == 24);
  // The quads' triangulation diagonals are flat and do not count.
  CHECK(sharp_edges_by_dihedral(chamfer, 30.0).size() == 48);
  CHECK(sharp_edges_by_dihedral(chamfer, 1.0).size() == 48);

  // The counts the data README gives.
  CHECK(sharp_edges_by_dihedral(read_triangle_mesh(data_dir + "/fandisk_pmp.off"), 30.0).size() ==
        722);
  CHECK(sharp_edges_by_dihedral(read_triangle_mesh(data_dir + "/block_vhacd.off"), 30.0).size() ==
        728);
}

TEST_CASE("tools: .fea files") {
  const TriangleMesh mesh = read_triangle_mesh(data_dir + "/abc_00000006_trimesh.obj");
  const auto truth = read_fea(data_dir + "/abc_00000006_sharp_edges.fea", mesh);
  CHECK(truth.size() == 982);
  for (const auto& s : truth) CHECK((s.b - s.a).norm() > 0);
  CHECK_THROWS_AS(read_fea(data_dir + "/no_such_file.fea", mesh), IoError);
  // Indices beyond a small mesh are refused.
  CHECK_THROWS_AS(read_fea(data_dir + "/abc_00000006_sharp_edges.fea", make_cube().mesh), IoError);
  CHECK_THROWS_AS(read_triangle_mesh(data_dir + "/no_such_mesh.off"), IoError);
}

TEST_CASE("tools: the sampler is deterministic and stays on the surface") {
  const Shape shape = make_rounded_and_sharp_part();
  const auto a = sample_surface(shape.mesh, 5000, 42);
  const auto b = sample_surface(shape.mesh, 5000, 42);
  const auto c = sample_surface(shape.mesh, 5000, 43);
  REQUIRE(a.size() == 5000);
  CHECK(a == b);
  CHECK(a != c);
  // The first samples never change: the generator is our own, not the platform's.
  const auto first = sample_surface(make_cube().mesh, 1, 1);
  REQUIRE(first.size() == 1);
  CHECK(first == sample_surface(make_cube().mesh, 1, 1));

  SECTION("every sample lies on a triangle") {
    for (const Vec3& p : a) {
      double best = 1e9;
      for (const auto& t : shape.mesh.triangles)
        best = std::min(best, distance_to_triangle(p, shape.mesh.vertices[t[0]],
                                                   shape.mesh.vertices[t[1]],
                                                   shape.mesh.vertices[t[2]]));
      REQUIRE(best < 1e-5);
    }
  }
  SECTION("uniform by area: each cube face gets about a sixth") {
    const auto samples = sample_surface(make_cube().mesh, 60000, 7);
    int on_top = 0;
    for (const Vec3& p : samples)
      if (std::abs(p[2] - 0.5f) < 1e-6f) ++on_top;
    // Binomial(60000, 1/6): standard deviation 91.
    CHECK(std::abs(on_top - 10000) < 500);
  }
  SECTION("noise moves points off the surface by about sigma") {
    const auto noisy = sample_surface(make_cube().mesh, 20000, 7, 0.01);
    const double sigma = 0.01 * std::sqrt(3.0);
    double sum_sq = 0;
    int count = 0;
    for (const Vec3& p : noisy) {
      // Distance to the top face plane, for points well inside the top face.
      if (std::abs(p[0]) < 0.4f && std::abs(p[1]) < 0.4f && p[2] > 0.4f) {
        sum_sq += (p[2] - 0.5) * (p[2] - 0.5);
        ++count;
      }
    }
    REQUIRE(count > 1000);
    CHECK(std::sqrt(sum_sq / count) == Approx(sigma).epsilon(0.1));
  }
  SECTION("spacing and bad arguments") {
    CHECK(mean_spacing(make_cube().mesh, 600) == Approx(0.1));
    CHECK(sample_surface(make_cube().mesh, 0, 1).empty());
    CHECK_THROWS_AS(sample_surface(TriangleMesh{}, 10, 1), InvalidInput);
    CHECK_THROWS_AS(sample_surface(make_cube().mesh, 10, 1, -1.0), InvalidInput);
  }
}

TEST_CASE("tools: shapes are closed surfaces with consistent sharp curves") {
  for (const Shape& shape : all_shapes()) {
    INFO(shape.name);
    // Closed: every edge has exactly two triangles, so no dihedral edge is a border.
    const auto sharp = sharp_edges_by_dihedral(shape.mesh, 20.0);
    CHECK(surface_area(shape.mesh) > 0);
    for (const auto& curve : shape.sharp_curves) CHECK(curve.size() >= 2);
    // Every listed curve is a crease of the mesh and vice versa (the tessellated walls are
    // 2.8 degrees apart, far below 20).
    const double truth_length = length_of(sharp_segments(shape));
    CHECK(length_of(sharp) == Approx(truth_length).epsilon(1e-5));
    const double tau = 1e-3;
    const Score s = score_lines(line_mesh(shape.sharp_curves), sharp, tau);
    CHECK(s.precision == Approx(1.0));
    CHECK(s.recall == Approx(1.0));
  }
  CHECK(make_cube().sharp_curves.size() == 6);  // two closed squares, four vertical edges
  CHECK(make_cylinder().sharp_curves.size() == 2);
  CHECK(make_cylinder_with_hole().sharp_curves.size() == 4);
  CHECK(surface_area(make_cylinder().mesh) == Approx(M_PI * 0.5 * 0.5 * 2 + M_PI).epsilon(1e-3));
  CHECK(surface_area(make_cylinder_with_hole().mesh) ==
        Approx(2 * M_PI * (0.25 - 0.04) + M_PI + 2 * M_PI * 0.2).epsilon(1e-3));
  // The fillet's two tangent seams are not sharp: only 3 straight creases along the part.
  CHECK(make_rounded_and_sharp_part().sharp_curves.size() == 2 + 3);
  CHECK_THROWS_AS(make_shallow_crease(120), InvalidInput);
  // The roof's ridge is a 25 degree crease: found at 20, not at 30.
  const Shape roof = make_shallow_crease(25);
  CHECK(sharp_edges_by_dihedral(roof.mesh, 20).size() ==
        sharp_edges_by_dihedral(roof.mesh, 30).size() + 1);  // the ridge is one mesh edge
}

TEST_CASE("tools: the phone and the pump housing (the paper's Table 1) cover their surface once") {
  // Their flat faces are grids of rectangles around the keys and bores, with T-junctions:
  // the area says that every part of the surface is covered exactly once.
  constexpr double w = 0.5, h = 1.0, r = 0.08, t = 0.12, key = 0.02;
  const double outline = w * h - (4 - M_PI) * r * r;
  const double perimeter = 2 * (w + h) - 8 * r + 2 * M_PI * r;
  const double keys = 12 * 2 * (0.1 + 0.07) * key + 2 * (0.3 + 0.08) * key;
  const Shape phone = make_phone();
  CHECK(surface_area(phone.mesh) == Approx(2 * outline + perimeter * t + keys).epsilon(1e-3));
  CHECK(phone.sharp_curves.size() == 2 + 13 * 6);
  const Shape pump = make_pump_housing();
  const double bore = M_PI * 0.15 * 0.15;
  CHECK(surface_area(pump.mesh) ==
        Approx(2 * (1.2 * 0.8 - 2 * bore) + 2 * (1.2 + 0.8) * 0.6 + 2 * 2 * M_PI * 0.15 * 0.6)
            .epsilon(1e-3));
  CHECK(pump.sharp_curves.size() == 2 + 4 + 4);
}

TEST_CASE("tools: the scorer") {
  const Shape cube = make_cube();
  const auto truth = sharp_segments(cube);
  const double tau = 0.02;

  SECTION("perfect lines") {
    const Score s = score_lines(line_mesh(cube.sharp_curves), truth, tau);
    CHECK(s.precision == Approx(1.0));
    CHECK(s.recall == Approx(1.0));
    CHECK(s.f1 == Approx(1.0));
    CHECK(max_vertex_distance(line_mesh(cube.sharp_curves), truth) == Approx(0).margin(1e-6));
  }
  SECTION("lines shifted by 3 tau match nothing") {
    // Shifted diagonally out of the cube, so no edge comes near another.
    const float d = float(3 * tau / std::sqrt(3.0)) * 1.01f;
    const LineMesh shifted = line_mesh({{Vec3(-2, 0.5f, 0.5f), Vec3(2, 0.5f, 0.5f)}});
    const Score s = score_lines(line_mesh({{Vec3(-0.5f, 0.5f, 0.5f), Vec3(0.5f, 0.5f, 0.5f)}},
                                          Vec3(0, d, d)),
                                truth, tau);
    CHECK(s.precision == 0.0);
    CHECK(s.recall == 0.0);
    CHECK(s.f1 == 0.0);
    const Score far = score_lines(shifted, {{Vec3(-2, 0.5f + 3 * tau, 0.5f),
                                             Vec3(2, 0.5f + 3 * tau, 0.5f)}},
                                  tau);
    CHECK(far.precision == 0.0);
    CHECK(far.recall == 0.0);
  }
  SECTION("a line within tau counts, the distance is exact") {
    const std::vector<LineSegment> one = {{Vec3(0, 0, 0), Vec3(1, 0, 0)}};
    const Score near = score_lines(line_mesh({{Vec3(0, 0.9f * tau, 0), Vec3(1, 0.9f * tau, 0)}}),
                                   one, tau);
    CHECK(near.precision == Approx(1.0));
    CHECK(near.recall == Approx(1.0));
    const Score just_out =
        score_lines(line_mesh({{Vec3(0, 1.1f * tau, 0), Vec3(1, 1.1f * tau, 0)}}), one, tau);
    CHECK(just_out.precision == 0.0);
    CHECK(just_out.recall == 0.0);
    CHECK(max_vertex_distance(line_mesh({{Vec3(0.5f, 0.3f, 0.4f), Vec3(2, 0, 0)}}), one) ==
          Approx(1.0));
  }
  SECTION("half the length") {
    const std::vector<LineSegment> one = {{Vec3(0, 0, 0), Vec3(1, 0, 0)}};
    const Score s = score_lines(line_mesh({{Vec3(0, 0, 0), Vec3(0.5f, 0, 0)}}), one, tau);
    CHECK(s.precision == Approx(1.0));
    CHECK(s.recall == Approx(0.5).margin(tau));  // the tolerance reaches tau past the end
  }
  SECTION("topology counts") {
    // The cube's edges as one graph: 8 corners of degree 3, no open end, one component.
    LineMesh lines;
    std::vector<LineMesh::VertexHandle> v;
    for (int i = 0; i < 8; ++i)
      v.push_back(lines.add_vertex(Vec3(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f,
                                        i & 4 ? 0.5f : -0.5f)));
    for (int i = 0; i < 8; ++i)
      for (int bit : {1, 2, 4})
        if (!(i & bit)) lines.new_edge(v[i], v[i | bit]);
    const Score s = score_lines(lines, truth, tau);
    CHECK(s.precision == Approx(1.0));
    CHECK(s.recall == Approx(1.0));
    CHECK(s.open_ends == 0);
    CHECK(s.junctions == 8);
    CHECK(s.components == 1);
    // Two separate open chains.
    const Score t = score_lines(line_mesh({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)},
                                           {Vec3(0, 5, 0), Vec3(1, 5, 0)}}),
                                truth, tau);
    CHECK(t.open_ends == 4);
    CHECK(t.junctions == 0);
    CHECK(t.components == 2);
  }
  SECTION("empty output and bad tolerance") {
    const Score s = score_lines(LineMesh(), truth, tau);
    CHECK(s.precision == 0.0);
    CHECK(s.recall == 0.0);
    CHECK(s.components == 0);
    CHECK_THROWS_AS(score_lines(LineMesh(), truth, 0.0), InvalidInput);
    CHECK_THROWS_AS(score_lines(LineMesh(), truth, std::nan("")), InvalidInput);
  }
  SECTION("points") {
    const std::vector<Vec3> on = {Vec3(0, -0.5f, -0.5f), Vec3(0.2f, -0.5f, -0.5f),
                                  Vec3(0.1f, 0.1f, 0.1f)};
    const Score s = score_points(on, truth, tau);
    CHECK(s.precision == Approx(2.0 / 3.0));
    CHECK(s.recall > 0);
    CHECK(s.recall < 0.01);
  }
}

TEST_CASE("tools: closed loop detection") {
  const auto rim = circle(0.5f, 0.0f, 128);
  const double tau = 0.02;

  SECTION("the loop itself, and a coarser loop near it") {
    CHECK(closed_loops_recovered(line_mesh({rim}), {rim}, tau) == 1);
    CHECK(closed_loops_recovered(line_mesh({circle(0.51f, 0.005f, 40)}), {rim}, tau) == 1);
  }
  SECTION("a loop with a gap is not closed") {
    // One missing edge: the gap (0.025) is within tau of its ends, so only the cycle test
    // can tell.
    std::vector<Vec3> open(rim.begin(), rim.end() - 1);
    CHECK(closed_loops_recovered(line_mesh({open}), {rim}, tau) == 0);
    std::vector<Vec3> wider(rim.begin(), rim.end() - 4);
    CHECK(closed_loops_recovered(line_mesh({wider}), {rim}, tau) == 0);
  }
  SECTION("a gap bridged by a detour away from the curve does not count") {
    std::vector<Vec3> open(rim.begin(), rim.end() - 8);
    open.push_back(Vec3(0, 0, 0));  // through the centre, far from the rim
    open.push_back(rim.front());
    CHECK(closed_loops_recovered(line_mesh({open}), {rim}, tau) == 0);
  }
  SECTION("a chain that runs around and doubles back has no cycle around the curve") {
    // Out along the whole rim at radius 0.505 and back at 0.495: every point of the rim is
    // near the output, and the output is connected, but no cycle winds around.
    std::vector<Vec3> there_and_back;
    for (int i = 0; i < 128; ++i) {
      const double a = 2 * M_PI * i / 128;
      there_and_back.emplace_back(0.505f * float(std::cos(a)), 0.505f * float(std::sin(a)), 0.f);
    }
    for (int i = 127; i >= 0; --i) {
      const double a = 2 * M_PI * i / 128;
      there_and_back.emplace_back(0.495f * float(std::cos(a)), 0.495f * float(std::sin(a)), 0.f);
    }
    CHECK(closed_loops_recovered(line_mesh({there_and_back}), {rim}, tau) == 0);
    // Closing it at the far end makes a cycle, but one that goes out and back: still 0.
    there_and_back.push_back(there_and_back.front());
    CHECK(closed_loops_recovered(line_mesh({there_and_back}), {rim}, tau) == 0);
  }
  SECTION("a loop with a spur and a second strand still counts once") {
    auto curves = std::vector<std::vector<Vec3>>{
        rim, {rim[10], Vec3(0.3f, 0.1f, 0)}, {rim[20], rim[21], rim[22]}};
    CHECK(closed_loops_recovered(line_mesh(curves), {rim}, tau) == 1);
  }
  SECTION("the four rims of the holed cylinder, one missing") {
    const Shape shape = make_cylinder_with_hole();
    CHECK(closed_loops_recovered(line_mesh(shape.sharp_curves), shape.sharp_curves, tau) == 4);
    std::vector<std::vector<Vec3>> three(shape.sharp_curves.begin(), shape.sharp_curves.end() - 1);
    CHECK(closed_loops_recovered(line_mesh(three), shape.sharp_curves, tau) == 3);
    // Open curves are not counted as loops.
    CHECK(closed_loops_recovered(line_mesh(three), {{Vec3(0, 0, 0), Vec3(1, 0, 0)}}, tau) == 0);
  }
}

TEST_CASE("tools: the bundled samples are the documented ones") {
  // samples/README.md: 20000 points per shape, seed 2005, regenerated by make_samples.
  for (const Shape& shape : {make_cube(), make_stepped_block(), make_cylinder_with_hole(),
                             make_rounded_and_sharp_part()}) {
    INFO(shape.name);
    const auto cloud = read_point_cloud(std::string(FEATURELINES_SAMPLES_DIR) + "/" +
                                        shape.name + ".ply");
    CHECK(cloud.points == sample_surface(shape.mesh, 20000, 2005));
  }
}
