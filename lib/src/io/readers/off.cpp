// OFF (Geomview's object file format, ASCII): the vertices; the faces after them are not
// read. The variants NOFF (normals), COFF (colours) and STOFF (texture coordinates), and
// their combinations, add values to each vertex line.
#include "io/readers/readers.h"

#include <limits>

namespace featurelines::detail {
namespace {

// The next line that holds something other than a '#' comment, split into words.
bool next_words(Input& in, std::vector<std::string_view>& w) {
  std::string_view line;
  while (in.next_line(line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    split_words(line, w);
    if (!w.empty()) return true;
  }
  return false;
}

}  // namespace

PointCloud read_off(Input& in) {
  std::vector<std::string_view> w;
  if (!next_words(in, w)) in.fail("it is empty, not an OFF file");
  // The keyword: [ST][C][N]OFF (C and N in either order).
  std::string_view key = w[0];
  bool texture = false, colour = false, normal = false;
  if (key.substr(0, 2) == "ST") {
    texture = true;
    key.remove_prefix(2);
  }
  for (int i = 0; i < 2 && !key.empty(); ++i) {
    if (key[0] == 'C' && !colour) {
      colour = true;
      key.remove_prefix(1);
    } else if (key[0] == 'N' && !normal) {
      normal = true;
      key.remove_prefix(1);
    }
  }
  if (key == "4OFF" || key == "nOFF" || key == "4nOFF")
    in.fail_line("homogeneous (4OFF) and n-dimensional (nOFF) OFF files are not supported");
  if (key != "OFF") in.fail_line("it is not an OFF file (expected 'OFF', found " + quoted(w[0]) + ")");
  std::vector<std::string_view> counts(w.begin() + 1, w.end());
  if (!counts.empty() && counts[0] == "BINARY")
    in.fail_line("binary OFF is not supported; write it as ASCII OFF or PLY");
  if (counts.empty()) {
    if (!next_words(in, w)) in.fail("the file ends before the line of vertex, face and edge counts");
    counts = w;
  }
  if (counts.size() < 2 || counts.size() > 3)
    in.fail_line("expected the counts 'vertices faces [edges]', found " +
                 std::to_string(counts.size()) + " values");
  std::uint64_t vertices = 0, faces = 0, edges = 0;
  if (!parse_count(counts[0], vertices))
    in.fail_line("the vertex count " + quoted(counts[0]) + " is not a non-negative integer");
  if (!parse_count(counts[1], faces))
    in.fail_line("the face count " + quoted(counts[1]) + " is not a non-negative integer");
  if (counts.size() == 3 && !parse_count(counts[2], edges))
    in.fail_line("the edge count " + quoted(counts[2]) + " is not a non-negative integer");
  // The shortest vertex line is "0 0 0\n": six bytes (five for the last).
  if (!fits(vertices, 6, in.remaining() + 1) || vertices > std::numeric_limits<std::uint32_t>::max())
    in.fail("the header declares " + std::to_string(vertices) + " vertices, more than the " +
            std::to_string(in.remaining()) + " bytes after it can hold (the count is wrong or "
            "the file is truncated)");

  // Values per vertex line: x y z [nx ny nz] [colour: 1 index, or r g b, or r g b a] [u v].
  const std::size_t base = 3 + (normal ? 3 : 0) + (texture ? 2 : 0);
  auto allowed = [&](std::size_t n) {
    if (!colour) return n == base;
    return n == base + 1 || n == base + 3 || n == base + 4;
  };
  PointCloud cloud;
  cloud.points.reserve(static_cast<std::size_t>(vertices));
  if (normal) cloud.normals.reserve(static_cast<std::size_t>(vertices));
  for (std::uint64_t i = 0; i < vertices; ++i) {
    if (!next_words(in, w))
      in.fail("the file ends after " + std::to_string(i) + " of the " + std::to_string(vertices) +
              " vertices its header declares (it is truncated)");
    if (!allowed(w.size()))
      in.fail_line("a vertex line of this " + std::string(texture ? "ST" : "") +
                   (colour ? "C" : "") + (normal ? "N" : "") + "OFF file needs " +
                   std::to_string(base) + (colour ? " values and a colour" : " values") +
                   ", found " + std::to_string(w.size()) + " values");
    float v[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t t = 0; t < w.size(); ++t) {
      float value = 0;
      const NumberProblem problem = parse_float(w[t], value);
      if (problem != NumberProblem::kNone) in.fail_line(number_message(problem, w[t]));
      if (t < 6) v[t] = value;
    }
    cloud.points.emplace_back(v[0], v[1], v[2]);
    if (normal) cloud.normals.emplace_back(v[3], v[4], v[5]);
  }
  cloud.description = std::string(texture ? "ST" : "") + (colour ? "C" : "") +
                      (normal ? "N" : "") + "OFF: " + std::to_string(vertices) +
                      " vertices, x y z" + (normal ? " with normals nx ny nz" : "") +
                      (colour ? ", colours not used" : "") +
                      (texture ? ", texture coordinates not used" : "") + "; " +
                      std::to_string(faces) + " faces not read";
  return cloud;
}

}  // namespace featurelines::detail
