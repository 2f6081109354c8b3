// The exceptions of the library (errors.h): each kind of failure has its own class, catchable
// as the standard exception it derives from, with a message meant for the user.
#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/pipeline.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace featurelines;

namespace {

std::vector<Vec3> grid_plane(int n) {
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) points.emplace_back(float(i), float(j), 0.0f);
  return points;
}

}  // namespace

TEST_CASE("errors: unusable input is InvalidInput, a std::invalid_argument with a sentence") {
  const std::vector<Vec3> empty;
  CHECK_THROWS_AS(extract_feature_lines(empty, Parameters{}), std::invalid_argument);
  std::vector<Vec3> nan_cloud = grid_plane(20);
  nan_cloud[7][1] = std::nanf("");
  Parameters bad_k;
  bad_k.segmentation.k = 2;
  for (const auto& [what, run] :
       std::vector<std::pair<std::string, std::function<void()>>>{
           {"empty", [&] { extract_feature_lines(empty, Parameters{}); }},
           {"NaN", [&] { extract_feature_lines(nan_cloud, Parameters{}); }},
           {"too few", [&] { extract_feature_lines(grid_plane(3), Parameters{}); }},
           {"k out of range", [&] { extract_feature_lines(grid_plane(20), bad_k); }}}) {
    INFO(what);
    try {
      run();
      FAIL("no exception");
    } catch (const IoError&) {
      FAIL("an IoError");
    } catch (const InvalidInput& e) {
      const std::string message = e.what();
      CHECK(message.size() > 10);
      CHECK(message.find('\n') == std::string::npos);  // one line for the user
    }
  }
}

TEST_CASE("errors: a file that cannot be read is IoError, a std::runtime_error naming it") {
  const std::string path = "/nonexistent/featurelines_test_errors/cloud.ply";
  CHECK_THROWS_AS(read_point_cloud(path), std::runtime_error);
  try {
    read_point_cloud(path);
    FAIL("no exception");
  } catch (const InvalidInput&) {
    FAIL("an InvalidInput");
  } catch (const IoError& e) {
    CHECK_THAT(e.what(), Catch::Contains("cloud.ply"));
  }
  CHECK_THROWS_AS(write_lines_obj("/nonexistent/featurelines_test_errors/lines.obj", LineMesh{}),
                  IoError);
}

TEST_CASE("errors: a progress callback that returns false ends the run with Cancelled") {
  int calls = 0;
  try {
    extract_feature_lines(grid_plane(30), Parameters{}, [&](double, const char*) {
      ++calls;
      return false;
    });
    FAIL("no exception");
  } catch (const IoError&) {
    FAIL("an IoError");
  } catch (const Cancelled& e) {
    CHECK(std::string(e.what()) == "cancelled by the caller");
    CHECK(calls == 1);  // at the first report, nothing more is done
  }
  // A std::runtime_error, so a caller's catch-all for run-time failures sees it too.
  CHECK_THROWS_AS(extract_feature_lines(grid_plane(30), Parameters{},
                                        [](double, const char*) { return false; }),
                  std::runtime_error);
}
