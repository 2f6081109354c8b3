// The parameter table (parameter_table.h): every entry is complete and reaches its own
// field, the defaults are valid, values are parsed and checked by name, and README's table
// is the table's.
#include "featurelines/errors.h"
#include "featurelines/parameter_table.h"
#include "featurelines/pipeline.h"

#include <catch2/catch.hpp>
#include <cmath>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace featurelines;

namespace {

std::vector<double> values_of(const Parameters& p) {
  std::vector<double> values;
  for (const ParameterDescriptor& d : parameter_table()) values.push_back(d.get(p));
  return values;
}

}  // namespace

TEST_CASE("parameter table: names are unique and every entry is complete") {
  std::set<std::string> keys, flags, meshlab_names;
  for (const ParameterDescriptor& d : parameter_table()) {
    INFO(d.key);
    CHECK(keys.insert(d.key).second);
    CHECK(flags.insert(d.flag).second);
    CHECK(meshlab_names.insert(d.meshlab_name).second);
    CHECK(std::string(d.label).size() > 0);
    CHECK(std::string(d.help).size() > 10);
    CHECK(std::string(d.tooltip).size() > 10);
    CHECK(d.min <= d.max);
    if (d.kind == ParameterKind::choice) CHECK(d.choices.size() == std::size_t(d.max) + 1);
    if (d.kind == ParameterKind::integer || d.kind == ParameterKind::real)
      CHECK(d.value_name != nullptr);
    // Each entry finds itself by its flag and by its field name.
    CHECK(find_parameter(d.flag) == &d);
    const std::string key = d.key;
    CHECK(find_parameter(key.substr(key.rfind('.') + 1)) == &d);
  }
  CHECK(find_parameter("no_such_parameter") == nullptr);
  CHECK(find_parameter("min_crease_angle") == find_parameter("min-crease-angle"));
}

TEST_CASE("parameter table: the defaults are valid and each setter changes its own field only") {
  const Parameters defaults;
  CHECK_NOTHROW(validate(defaults));
  const std::vector<double> before = values_of(defaults);
  const auto& table = parameter_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const ParameterDescriptor& d = table[i];
    INFO(d.key);
    // A valid value other than the default: the other end of the range.
    const double other = before[i] == d.max ? (d.min_exclusive ? d.max / 2 : d.min) : d.max;
    Parameters p;
    d.set(p, other);
    const std::vector<double> after = values_of(p);
    for (std::size_t j = 0; j < table.size(); ++j) {
      INFO(table[j].key);
      CHECK(after[j] == (j == i ? other : before[j]));
    }
    CHECK_NOTHROW(validate(p));
  }
}

TEST_CASE("parameter table: the library-only step 7 factors are range-checked too") {
  Parameters p;
  p.polish.end_join_factor = -1;
  CHECK_THROWS_WITH(validate(p), "parameter polish.end_join_factor must be in [0, 1000]");
  p.polish.end_join_factor = std::nan("");
  CHECK_THROWS_WITH(validate(p), "parameter polish.end_join_factor must be in [0, 1000]");
  p.polish.end_join_factor = 0;  // off
  CHECK_NOTHROW(validate(p));
  p.polish.junction_shift_factor = 1e9;
  CHECK_THROWS_WITH(validate(p), "parameter polish.junction_shift_factor must be in [0, 1000]");
}

TEST_CASE("parameter table: values are parsed as 64-bit integers, numbers, booleans and names") {
  const ParameterDescriptor& k = *find_parameter("k");
  CHECK(parse_parameter_value(k, "20", "--k") == 20);
  CHECK_THROWS_WITH(parse_parameter_value(k, "2147483647", "--k"),
                    "--k must be an integer in [4, 1000], got 2147483647");
  CHECK_THROWS_WITH(parse_parameter_value(k, "4294967316", "--k"),  // 2^32 + 20
                    Catch::Contains("must be an integer in"));
  CHECK_THROWS_WITH(parse_parameter_value(k, "99999999999999999999", "--k"),
                    Catch::Contains("must be an integer in"));
  CHECK_THROWS_WITH(parse_parameter_value(k, "1.5", "--k"), Catch::Contains("expects an integer"));
  CHECK_THROWS_WITH(parse_parameter_value(k, "", "--k"), Catch::Contains("expects an integer"));
  const ParameterDescriptor& angle = *find_parameter("min-crease-angle");
  CHECK(parse_parameter_value(angle, "22.5", "x") == 22.5);
  CHECK_THROWS_WITH(parse_parameter_value(angle, "1e999", "x"), Catch::Contains("expects a number"));
  CHECK_THROWS_WITH(parse_parameter_value(angle, "nan", "x"), Catch::Contains("expects a number"));
  CHECK_THROWS_WITH(parse_parameter_value(angle, "400", "x"), "x must be in [0, 90], got 400");
  const ParameterDescriptor& polish = *find_parameter("polish");
  CHECK(parse_parameter_value(polish, "off", "x") == 0);
  CHECK(parse_parameter_value(polish, "1", "x") == 1);
  CHECK_THROWS(parse_parameter_value(polish, "2", "x"));
  const ParameterDescriptor& normals = *find_parameter("normals");
  CHECK(parse_parameter_value(normals, "knn", "x") == double(int(NormalEstimation::knn_pca)));
  CHECK_THROWS_WITH(parse_parameter_value(normals, "sideways", "x"),
                    Catch::Contains("one_ring, knn, input, auto"));
  CHECK(format_parameter_value(normals, double(int(NormalEstimation::automatic))) == "auto");
}

TEST_CASE("parameter table: README's table is the table's") {
  std::ifstream file(FEATURELINES_SAMPLES_DIR "/../README.md");
  REQUIRE(file);
  std::stringstream text;
  text << file.rdbuf();
  const std::string readme = text.str();
  const std::string expected = parameter_markdown_table();
  // The table runs from its header line to the first line that is not a table row.
  const std::size_t start = readme.find("| parameter | flag | default | range | meaning |");
  REQUIRE(start != std::string::npos);
  std::size_t end = start;
  while (end < readme.size() && readme[end] == '|') end = readme.find('\n', end) + 1;
  INFO("README.md's parameter table should read:\n" << expected);
  CHECK(readme.substr(start, end - start) == expected);
}
