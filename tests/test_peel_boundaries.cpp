// Step 1b (ours): peeling the crease boundaries between two large segments.
#include "featurelines/peel_boundaries.h"
#include "featurelines/errors.h"
#include "featurelines/segmentation.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

using namespace featurelines;

namespace {

// A grid of spacing 1 on two half-planes meeting along the y axis: z = 0 for x <= 0, and
// tilted up by `degrees` for x > 0. Segment 0 is the flat side, segment 1 the tilted one:
// two large segments with no small segment between them, as region growing leaves a
// shallow crease.
struct Roof {
  std::vector<Vec3> points;
  Segmentation segmentation;
  IndexLists one_rings;
  std::vector<Vec3> normals;
};

Roof make_roof(double degrees) {
  Roof roof;
  const double a = degrees * M_PI / 180.0;
  for (int j = 0; j < 15; ++j)
    for (int i = -10; i <= 10; ++i) {
      const double x = i, y = j + 0.01 * i;  // a slight shear: no exactly co-circular 1-rings
      roof.points.emplace_back(x <= 0 ? Vec3(float(x), float(y), 0)
                                      : Vec3(float(x * std::cos(a)), float(y),
                                             float(x * std::sin(a))));
      roof.segmentation.segment_of_point.push_back(i <= 0 ? 0 : 1);
    }
  roof.segmentation.segment_size = {15 * 11, 15 * 10};
  roof.one_rings = one_ring_neighborhoods(roof.points, k_nearest_neighbors(roof.points, 10));
  roof.normals = estimate_normals(roof.points, roof.one_rings);
  return roof;
}

}  // namespace

TEST_CASE("peel crease boundaries: a 30-degree crease between two large segments") {
  Roof roof = make_roof(30);
  BoundaryPeelingParameters parameters;
  parameters.large_segment_size = 50;
  const std::size_t peeled =
      peel_crease_boundaries(roof.one_rings, roof.normals, parameters, roof.segmentation);
  const Segmentation& s = roof.segmentation;

  SECTION("the boundary points along the whole crease become one-point segments") {
    CHECK(peeled >= 2 * 13);  // both sides of the crease, away from the grid's ends
    CHECK(s.segment_count() == 2 + peeled);
    for (Index p = 0; p < roof.points.size(); ++p)
      if (s.segment_of_point[p] >= 2) {
        CHECK(s.segment_size[s.segment_of_point[p]] == 1);
        CHECK(std::abs(roof.points[p][0]) <= 1.5f);  // within about one spacing of x = 0
      }
  }
  SECTION("sizes stay consistent") {
    CHECK(std::accumulate(s.segment_size.begin(), s.segment_size.end(), std::size_t(0)) ==
          roof.points.size());
    for (Index size : s.segment_size) CHECK(size > 0);
  }
  SECTION("points far from the crease stay in their large segment") {
    for (Index p = 0; p < roof.points.size(); ++p)
      if (std::abs(roof.points[p][0]) > 3) CHECK(s.segment_of_point[p] < 2);
  }
}

TEST_CASE("peel crease boundaries: a smooth boundary and small segments are left alone") {
  BoundaryPeelingParameters parameters;
  parameters.large_segment_size = 50;
  SECTION("two segments on planes 5 degrees apart: no crease, nothing peeled") {
    Roof roof = make_roof(5);
    CHECK(peel_crease_boundaries(roof.one_rings, roof.normals, parameters,
                                 roof.segmentation) == 0);
    CHECK(roof.segmentation.segment_count() == 2);
  }
  SECTION("a crease next to a small segment is not a boundary between large ones") {
    Roof roof = make_roof(30);
    parameters.large_segment_size = 160;  // segment 1 (150 points) is small
    CHECK(peel_crease_boundaries(roof.one_rings, roof.normals, parameters,
                                 roof.segmentation) == 0);
  }
  SECTION("mismatched sizes throw") {
    Roof roof = make_roof(30);
    roof.normals.pop_back();
    CHECK_THROWS_AS(peel_crease_boundaries(roof.one_rings, roof.normals, parameters,
                                           roof.segmentation),
                    InvalidInput);
  }
}

TEST_CASE("peel crease boundaries: deterministic") {
  BoundaryPeelingParameters parameters;
  parameters.large_segment_size = 50;
  Roof a = make_roof(30), b = make_roof(30);
  peel_crease_boundaries(a.one_rings, a.normals, parameters, a.segmentation);
  peel_crease_boundaries(b.one_rings, b.normals, parameters, b.segmentation);
  CHECK(a.segmentation.segment_of_point == b.segmentation.segment_of_point);
}
