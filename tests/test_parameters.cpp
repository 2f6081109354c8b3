// The parameters of the whole pipeline (parameters.h): validate() refuses every value out of
// the table's range by name (issue 9), and the library itself checks them.
#include "featurelines/errors.h"
#include "featurelines/parameter_table.h"
#include "featurelines/parameters.h"
#include "featurelines/pipeline.h"

#include <catch2/catch.hpp>

#include <limits>
#include <string>
#include <vector>

using namespace featurelines;

namespace {

std::string message_of(const Parameters& p) {
  try {
    validate(p);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("parameters: validate refuses every out-of-range value, naming the parameter") {
  for (const ParameterDescriptor& d : parameter_table()) {
    INFO(d.key);
    for (double bad : {d.max + 1, d.min - 1}) {
      if (bad <= d.max && bad >= d.min) continue;  // 2^53 + 1 rounds to 2^53
      Parameters p;
      d.set(p, bad);
      if (d.get(p) == bad) {  // representable in the field (an unsigned seed cannot be -1)
        CHECK_THAT(message_of(p), Catch::Contains(d.key) && Catch::Contains(d.flag));
      }
    }
    if (d.min_exclusive) {
      Parameters p;
      d.set(p, d.min);
      CHECK_THAT(message_of(p), Catch::Contains(d.key));
    }
  }
  Parameters p;
  p.polish.short_ending_long_branch = 0;
  CHECK_THAT(message_of(p), Catch::Contains("short_ending_long_branch"));
}

TEST_CASE("parameters: the library checks them, so the MeshLab filter gets the same checks") {
  std::vector<Vec3> points;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) points.emplace_back(float(i), float(j), 0.0f);
  Parameters p;
  p.min_crease_angle_degrees = 400;
  CHECK_THROWS_WITH(extract_feature_lines(points, p),
                    Catch::Contains("min_crease_angle_degrees") && Catch::Contains("[0, 90]"));
  p = Parameters{};
  p.segmentation.noise_threshold = -1;
  CHECK_THROWS_WITH(extract_feature_lines(points, p), Catch::Contains("noise_threshold"));
  p = Parameters{};
  p.polish.gap_closing_factor = 1e308;
  CHECK_THROWS_WITH(extract_feature_lines(points, p), Catch::Contains("gap_closing_factor"));
  p = Parameters{};
  p.graph.max_new_edge_factor = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(extract_feature_lines(points, p), Catch::Contains("max_new_edge_factor"));
}
