// The report of a run as JSON (report_json.h): it parses, and holds the figures of the run,
// the parameters as given and the choices made; count_lines on lines whose counts are known.
#include "featurelines/parameter_table.h"
#include "featurelines/pipeline.h"
#include "featurelines/report_json.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <catch2/catch.hpp>

#include <cctype>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace featurelines;

namespace {

/// A JSON value as parsed by the strict reader below (RFC 8259, no extensions).
struct Json {
  enum Kind { null, boolean, number, string, array, object } kind = null;
  bool truth = false;
  double value = 0;
  std::string text;
  std::vector<Json> items;        ///< an array's values, or an object's member values
  std::vector<std::string> keys;  ///< an object's member names, in order (items[i]'s)

  const Json& operator[](const std::string& key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return items[i];
    throw std::runtime_error("no member \"" + key + "\"");
  }
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& text) : s_(text) {}
  Json document() {
    Json v = value();
    space();
    if (i_ != s_.size()) fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r'))
      ++i_;
  }
  bool take(char c) {
    space();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(std::string("'") + c + "' expected");
  }
  bool word(const char* w) {
    const std::string t(w);
    if (s_.compare(i_, t.size(), t) != 0) return false;
    i_ += t.size();
    return true;
  }
  std::string string_value() {
    expect('"');
    std::string out;
    while (true) {
      if (i_ >= s_.size()) fail("unterminated string");
      const unsigned char c = static_cast<unsigned char>(s_[i_++]);
      if (c == '"') return out;
      if (c < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += static_cast<char>(c);
        continue;
      }
      if (i_ >= s_.size()) fail("unterminated escape");
      const char e = s_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (i_ + 4 > s_.size()) fail("short \\u escape");
          const long code = std::strtol(s_.substr(i_, 4).c_str(), nullptr, 16);
          i_ += 4;
          if (code >= 0x80) fail("only ASCII \\u escapes are expected here");
          out += static_cast<char>(code);
          break;
        }
        default: fail("bad escape");
      }
    }
  }
  Json value() {
    space();
    if (i_ >= s_.size()) fail("value expected");
    Json v;
    const char c = s_[i_];
    if (c == '{') {
      v.kind = Json::object;
      ++i_;
      if (take('}')) return v;
      do {
        space();
        const std::string key = string_value();
        expect(':');
        for (const std::string& k : v.keys)
          if (k == key) fail("duplicate key " + key);
        v.keys.push_back(key);
        v.items.push_back(value());
      } while (take(','));
      expect('}');
    } else if (c == '[') {
      v.kind = Json::array;
      ++i_;
      if (take(']')) return v;
      do v.items.push_back(value());
      while (take(','));
      expect(']');
    } else if (c == '"') {
      v.kind = Json::string;
      v.text = string_value();
    } else if (word("true")) {
      v.kind = Json::boolean;
      v.truth = true;
    } else if (word("false")) {
      v.kind = Json::boolean;
    } else if (word("null")) {
      v.kind = Json::null;
    } else {
      // -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
      const std::size_t start = i_;
      if (s_[i_] == '-') ++i_;
      auto digits = [&] {
        const std::size_t first = i_;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
        if (i_ == first) fail("digit expected");
      };
      if (i_ < s_.size() && s_[i_] == '0') ++i_;
      else digits();
      if (i_ < s_.size() && s_[i_] == '.') {
        ++i_;
        digits();
      }
      if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
        ++i_;
        if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
        digits();
      }
      v.kind = Json::number;
      v.value = std::strtod(s_.substr(start, i_ - start).c_str(), nullptr);
    }
    return v;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

Json parse(const std::string& text) { return JsonReader(text).document(); }

LineMesh::VertexHandle add(LineMesh& mesh, float x, float y) {
  return mesh.add_vertex(LineMesh::Point(x, y, 0));
}

}  // namespace

TEST_CASE("report json: the strict reader of this test refuses what is not JSON") {
  CHECK(parse("{\"a\": [1, -2.5e3, true, null, \"x\\ny\"]}")["a"].items[1].value == -2500);
  for (const char* bad : {"{\"a\": 1,}", "{\"a\": 01}", "{\"a\": nan}", "{\"a\": 1} x",
                          "{\"a\": \"\n\"}", "{\"a\": 1, \"a\": 2}", "[1 2]"}) {
    INFO(bad);
    CHECK_THROWS(parse(bad));
  }
}

TEST_CASE("report json: count_lines on lines whose counts are known") {
  // A T (three arms from one junction) and, apart, a square loop: 4 polylines (the T's arms
  // and the loop), 3 open ends, 1 junction, 1 face loop (the square; the T bounds nothing).
  LineMesh lines;
  const auto centre = add(lines, 0, 0);
  for (const auto& end : {std::pair<float, float>{-2, 0}, {2, 0}, {0, -2}}) {
    const auto middle = add(lines, end.first / 2, end.second / 2);
    lines.new_edge(centre, middle);
    lines.new_edge(middle, add(lines, end.first, end.second));
  }
  const auto a = add(lines, 10, 0), b = add(lines, 11, 0), c = add(lines, 11, 1),
             d = add(lines, 10, 1);
  lines.new_edge(a, b);
  lines.new_edge(b, c);
  lines.new_edge(c, d);
  lines.new_edge(d, a);
  const LineCounts counts = count_lines(lines);
  CHECK(counts.vertices == 11);
  CHECK(counts.edges == 10);
  CHECK(counts.polylines == 4);
  CHECK(counts.open_ends == 3);
  CHECK(counts.junctions == 1);
  CHECK(counts.face_loops == 1);
  const LineCounts none = count_lines(LineMesh{});
  CHECK(none.vertices + none.edges + none.polylines + none.face_loops + none.open_ends +
            none.junctions ==
        0);
}

TEST_CASE("report json: the report of a cube run parses and holds the run's figures") {
  const std::vector<Vec3> points = tools::sample_surface(tools::make_cube().mesh, 8000, 7);
  Parameters parameters;
  parameters.segmentation.k = 17;
  parameters.min_crease_angle_degrees = 22.5;
  const Result result = extract_feature_lines(points, parameters);
  const std::string input = "dir \"quoted\"\\cube\tsampled.ply";  // escapes needed
  const std::string text = report_json(result, parameters, input);
  CHECK_THAT(text, Catch::EndsWith("}\n"));
  const Json json = parse(text);
  REQUIRE(json.kind == Json::object);
  CHECK(json.keys == std::vector<std::string>{"program", "version", "input", "parameters",
                                              "table1", "table2", "counts"});
  CHECK(json["program"].text == "featurelines");
  CHECK(json["input"].text == input);

  const Report& r = result.report;
  const Json& table1 = json["table1"];
  const std::vector<std::pair<std::string, GraphSize>> graphs = {
      {"G_all", r.g_all},
      {"G_large_neighbors", r.g_large_neighbors},
      {"G_pruned_mst", r.g_pruned_mst},
      {"G_pruned_branches", r.g_pruned_branches},
      {"G_grown_1", r.g_grown_wrong_endings},
      {"G_grown_2", r.g_grown},
      {"G_clean", r.g_clean},
      {"G_polished", r.g_polished}};
  CHECK(table1.keys.size() == graphs.size());
  for (const auto& [name, size] : graphs) {
    INFO(name);
    CHECK(table1[name]["vertices"].value == double(size.vertices));
    CHECK(table1[name]["edges"].value == double(size.edges));
  }
  CHECK(r.g_all.vertices > 0);
  CHECK(json["table2"]["segmentation"].value == r.seconds_segmentation);
  CHECK(json["table2"]["polish"].value == r.seconds_polish);

  const Json& counts = json["counts"];
  const LineCounts c = count_lines(result.lines);
  CHECK(counts["points"].value == 8000);
  CHECK(counts["segments"].value == double(r.segment_count));
  CHECK(counts["small_segments"].value == double(r.small_segment_count));
  CHECK(counts["line_vertices"].value == double(result.lines.n_vertices()));
  CHECK(counts["line_edges"].value == double(result.lines.n_edges()));
  CHECK(counts["polylines"].value == double(c.polylines));
  CHECK(counts["face_loops"].value == double(c.face_loops));
  CHECK(counts["open_ends"].value == double(c.open_ends));
  CHECK(counts["junctions"].value == double(c.junctions));

  // Every parameter of the table by its key, as given; then the automatic choices as made.
  const Json& given = json["parameters"];
  CHECK(given.keys.size() == parameter_table().size() + 1);
  for (const ParameterDescriptor& d : parameter_table()) {
    INFO(d.key);
    const Json& v = given[d.key];
    switch (d.kind) {
      case ParameterKind::boolean:
        REQUIRE(v.kind == Json::boolean);
        CHECK(v.truth == (d.get(parameters) != 0));
        break;
      case ParameterKind::choice:
        REQUIRE(v.kind == Json::string);
        CHECK(v.text == format_parameter_value(d, d.get(parameters)));
        break;
      default:
        REQUIRE(v.kind == Json::number);
        CHECK(v.value == d.get(parameters));
    }
  }
  CHECK(given["segmentation.k"].value == 17);
  CHECK(given["min_crease_angle_degrees"].value == 22.5);
  CHECK(given["graph.large_segment_size"].value == 0);  // as given: automatic
  const Json& chosen = given["chosen"];
  CHECK(chosen["large_segment_size"].value == double(r.large_segment_size));
  CHECK(chosen["large_segment_size"].value > 1);
  CHECK(chosen["normals"].text == r.normals);
  CHECK(chosen["noise_level"].value == r.noise_level);  // shortest round-trip digits
}
