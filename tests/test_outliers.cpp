// Ours (issue 12): points off the surface are set aside before the 1-rings.
#include "featurelines/outliers.h"
#include "featurelines/errors.h"
#include "featurelines/pipeline.h"
#include "featurelines/segmentation.h"
#include "featurelines/tools/evaluation.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include "test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace featurelines;

namespace {

// A jittered 40 x 40 grid of spacing 1 on z = 0, then 6 stray points 3 spacings above it
// and a loose group of 20 stray points far away. Returns the index of the first stray one.
std::size_t plane_with_strays(std::vector<Vec3>& points, double scale, Vec3 offset) {
  testing::Random random(7);
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i)
      points.emplace_back(float(i + random.uniform(-0.2, 0.2)), float(j + random.uniform(-0.2, 0.2)), 0.0f);
  const std::size_t first = points.size();
  for (int s = 0; s < 6; ++s) points.emplace_back(float(5 + 5 * s), float(7 + 4 * s), 3.0f);
  for (int s = 0; s < 20; ++s)
    points.emplace_back(float(random.uniform(100, 160)), float(random.uniform(100, 160)),
                        float(random.uniform(50, 110)));
  for (Vec3& p : points) p = p * float(scale) + offset;
  return first;
}

}  // namespace

TEST_CASE("outliers: stray points above the surface and far from it are found, the surface kept") {
  std::vector<Vec3> points;
  const std::size_t first = plane_with_strays(points, 1.0, Vec3(0, 0, 0));
  const std::vector<char> outlier = find_outliers(points, k_nearest_neighbors(points, 15));
  for (std::size_t i = first; i < points.size(); ++i) CHECK(outlier[i] == 1);
  for (std::size_t i = 0; i < first; ++i) CHECK(outlier[i] == 0);
}

TEST_CASE("outliers: the same points at any neighbourhood size, small or large") {
  // k / 4 picks the lower quartile's rank: a branch-free path up to rank 7, a sort beyond.
  std::vector<Vec3> points;
  const std::size_t first = plane_with_strays(points, 1.0, Vec3(0, 0, 0));
  for (int k : {8, 15, 31, 32}) {
    INFO("k = " << k);
    const std::vector<char> outlier = find_outliers(points, k_nearest_neighbors(points, k));
    for (std::size_t i = first; i < points.size(); ++i) CHECK(outlier[i] == 1);
    for (std::size_t i = 0; i < first; ++i) CHECK(outlier[i] == 0);
  }
}

TEST_CASE("outliers: the test is scale-free and moves with the cloud") {
  std::vector<Vec3> a, b;
  plane_with_strays(a, 1.0, Vec3(0, 0, 0));
  plane_with_strays(b, 1e-3, Vec3(250, -40, 7));
  CHECK(find_outliers(a, k_nearest_neighbors(a, 15)) == find_outliers(b, k_nearest_neighbors(b, 15)));
}

TEST_CASE("outliers: without_outliers drops them from every list and empties their own") {
  IndexLists lists;
  const std::vector<Index> l0{1, 2, 3}, l1{0, 3}, l2{3}, l3{0, 1, 2};
  lists.append(l0.begin(), l0.end());
  lists.append(l1.begin(), l1.end());
  lists.append(l2.begin(), l2.end());
  lists.append(l3.begin(), l3.end());
  const IndexLists out = without_outliers(lists, {0, 0, 0, 1});
  REQUIRE(out.size() == 4);
  CHECK(std::vector<Index>(out[0].begin(), out[0].end()) == std::vector<Index>{1, 2});
  CHECK(std::vector<Index>(out[1].begin(), out[1].end()) == std::vector<Index>{0});
  CHECK(out[2].empty());
  CHECK(out[3].empty());
  CHECK_THROWS_AS(without_outliers(lists, {0, 1}), InvalidInput);
}

TEST_CASE("outliers: on a cube with 1% stray points the lines stay on the edges, and a flag keeps them") {
  const tools::Shape cube = tools::make_cube();
  std::vector<Vec3> points = tools::sample_surface(cube.mesh, 20000, 3);
  testing::Random random(11);
  for (int s = 0; s < 200; ++s)
    points.emplace_back(float(random.uniform(-0.5, 0.5)), float(random.uniform(-0.5, 0.5)),
                        float(random.uniform(-0.5, 0.5)));
  const double spacing = tools::mean_spacing(cube.mesh, 20000);
  const auto truth = tools::sharp_segments(cube);

  const Result with = extract_feature_lines(points, Parameters{});
  Parameters keep;
  keep.segmentation.remove_outliers = false;
  const Result without = extract_feature_lines(points, keep);
  CHECK(with.report.outlier_count >= 100);
  CHECK(with.report.outlier_count <= 230);
  CHECK(without.report.outlier_count == 0);
  // No line vertex inside the cube: every one lies on (near) its surface.
  for (auto v : with.lines.vertices()) {
    const Vec3 p = with.lines.point(v);
    const float depth = 0.5f - std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    CHECK(depth < 2 * spacing);
  }
  const tools::Score s_with = tools::score_lines(with.lines, truth, 2 * spacing);
  const tools::Score s_without = tools::score_lines(without.lines, truth, 2 * spacing);
  CHECK(s_with.precision > s_without.precision);
  CHECK(s_with.f1 > 0.9);
}
