// The run's report as JSON: what the tables print, plus what the user needs to reproduce
// the run (the parameters after the automatic choices) and to check it (counts).
#include "featurelines/report_json.h"

#include "featurelines/parameter_table.h"
#include "featurelines/version.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace featurelines {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

std::string number(std::size_t value) { return std::to_string(value); }
std::string boolean(bool value) { return value ? "true" : "false"; }

// An object written member by member, with two-space indentation.
class Object {
 public:
  explicit Object(int depth) : depth_(depth) {}
  Object& add(const std::string& key, const std::string& json_value) {
    members_.push_back(std::string(2 * (depth_ + 1), ' ') + quoted(key) + ": " + json_value);
    return *this;
  }
  std::string str() const {
    std::string out = "{\n";
    for (std::size_t i = 0; i < members_.size(); ++i)
      out += members_[i] + (i + 1 < members_.size() ? ",\n" : "\n");
    return out + std::string(2 * depth_, ' ') + "}";
  }

 private:
  int depth_;
  std::vector<std::string> members_;
};

std::string graph_size(const GraphSize& g) {
  return Object(2).add("vertices", number(g.vertices)).add("edges", number(g.edges)).str();
}

}  // namespace

LineCounts count_lines(const LineMesh& lines) {
  LineCounts counts;
  counts.vertices = lines.n_vertices();
  counts.edges = lines.n_edges();
  std::vector<std::size_t> degree(lines.n_vertices(), 0);
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    ++degree[lines.from_vertex_handle(h).idx()];
    ++degree[lines.to_vertex_handle(h).idx()];
  }
  for (std::size_t d : degree) {
    counts.open_ends += d == 1 ? 1 : 0;
    counts.junctions += d >= 3 ? 1 : 0;
  }
  counts.polylines = polylines(lines).size();
  counts.face_loops = face_loops(lines).size();
  return counts;
}

std::string report_json(const Result& result, const Parameters& parameters,
                        const std::string& input) {
  const Report& r = result.report;

  Object chosen(2);
  chosen.add("normals", quoted(r.normals))
      .add("noise_level", number(r.noise_level))
      .add("large_segment_size", number(r.large_segment_size));
  // Every parameter of the library's table, by its field name, as given.
  Object params(1);
  for (const ParameterDescriptor& d : parameter_table()) {
    const double value = d.get(parameters);
    std::string json;
    switch (d.kind) {
      case ParameterKind::boolean: json = boolean(value != 0); break;
      case ParameterKind::choice: json = quoted(format_parameter_value(d, value)); break;
      case ParameterKind::integer: json = format_parameter_value(d, value); break;
      case ParameterKind::real: json = number(value); break;
    }
    params.add(d.key, json);
  }
  params.add("chosen", chosen.str());

  Object table1(1);
  table1.add("G_all", graph_size(r.g_all))
      .add("G_large_neighbors", graph_size(r.g_large_neighbors))
      .add("G_pruned_mst", graph_size(r.g_pruned_mst))
      .add("G_pruned_branches", graph_size(r.g_pruned_branches))
      .add("G_grown_1", graph_size(r.g_grown_wrong_endings))
      .add("G_grown_2", graph_size(r.g_grown))
      .add("G_clean", graph_size(r.g_clean))
      .add("G_polished", graph_size(r.g_polished));
  Object table2(1);
  table2.add("segmentation", number(r.seconds_segmentation))
      .add("G_all", number(r.seconds_g_all))
      .add("G_pruned_mst", number(r.seconds_pruned_mst))
      .add("G_pruned_branches", number(r.seconds_pruned_branches))
      .add("wrong_endings", number(r.seconds_wrong_endings))
      .add("grow_and_connect", number(r.seconds_grow_connect))
      .add("G_clean", number(r.seconds_clean))
      .add("polish", number(r.seconds_polish));

  const LineCounts c = count_lines(result.lines);
  Object counts(1);
  counts.add("points", number(r.point_count))
      .add("segments", number(r.segment_count))
      .add("small_segments", number(r.small_segment_count))
      .add("outliers", number(r.outlier_count))
      .add("line_vertices", number(c.vertices))
      .add("line_edges", number(c.edges))
      .add("polylines", number(c.polylines))
      .add("face_loops", number(c.face_loops))
      .add("open_ends", number(c.open_ends))
      .add("junctions", number(c.junctions));

  Object root(0);
  root.add("program", quoted("featurelines"))
      .add("version", quoted(FEATURELINES_VERSION_STRING))
      .add("input", quoted(input))
      .add("parameters", params.str())
      .add("table1", table1.str())
      .add("table2", table2.str())
      .add("counts", counts.str());
  return root.str() + "\n";
}

}  // namespace featurelines
