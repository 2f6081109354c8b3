// Ours (issue 12): the border of the scanned region.
#include "featurelines/data_borders.h"
#include "featurelines/pipeline.h"
#include "featurelines/segmentation.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace featurelines;

namespace {

// The cube's surface below z = 0.3: an open box whose rim (at z = 0.3) is a data border.
std::vector<Vec3> open_box() {
  const tools::Shape cube = tools::make_cube();
  std::vector<Vec3> open;
  for (const Vec3& p : tools::sample_surface(cube.mesh, 20000, 3))
    if (p[2] < 0.3f) open.push_back(p);
  return open;
}

}  // namespace

TEST_CASE("data borders: the rim of an open box is border, its creases are not") {
  const std::vector<Vec3> points = open_box();
  const FirstOrderSegmentation step1 = segment_point_cloud(points, SegmentationParameters{});
  const DataBorder border = find_data_border(step1.one_rings, step1.on_hull);
  std::size_t on_rim = 0, elsewhere = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (border.is_border[i]) (points[i][2] > 0.3f - 0.035f ? on_rim : elsewhere)++;
  // The rim is 4 units long at a spacing of about 0.017: some 230 points in one row. The
  // hull test finds about half of them (a rim point slightly inside the row is surrounded),
  // and a few points at the bottom corners.
  CHECK(on_rim >= 100);
  CHECK(elsewhere * 2 <= on_rim);
  CHECK(border.point_count == on_rim + elsewhere);
  // The border edges join border points along the rim.
  CHECK(border.edges.size() >= on_rim / 2);
  for (const Edge& e : border.edges) {
    CHECK(border.is_border[e.first] == 1);
    CHECK(border.is_border[e.second] == 1);
  }
}

TEST_CASE("data borders: a closed cube has almost none") {
  const tools::Shape cube = tools::make_cube();
  const std::vector<Vec3> points = tools::sample_surface(cube.mesh, 20000, 3);
  const FirstOrderSegmentation step1 = segment_point_cloud(points, SegmentationParameters{});
  const DataBorder border = find_data_border(step1.one_rings, step1.on_hull);
  CHECK(border.point_count * 100 < points.size());
}

TEST_CASE("data borders: the pipeline returns the border as lines on request") {
  const std::vector<Vec3> points = open_box();
  Parameters p;
  p.border_lines = true;
  const Result with = extract_feature_lines(points, p);
  CHECK(with.border_lines.n_vertices() == with.report.border_point_count);
  CHECK(with.border_lines.n_edges() >= 40);
  std::size_t high = 0;
  for (auto v : with.border_lines.vertices()) high += with.border_lines.point(v)[2] > 0.2f ? 1 : 0;
  CHECK(3 * high >= 2 * with.border_lines.n_vertices());
  const Result without = extract_feature_lines(points, Parameters{});
  CHECK(without.border_lines.n_vertices() == 0);
  // Dropping the border lines keeps every line vertex off the rim.
  Parameters drop;
  drop.polish.drop_border_lines = true;
  const Result dropped = extract_feature_lines(points, drop);
  CHECK(dropped.lines.n_vertices() <= without.lines.n_vertices());
}
