// Wavefront OBJ: the "v" lines are the points. "vn" lines become the normals only when
// there is exactly one per "v" and no face (a point cloud as MeshLab writes it); with faces
// a normal belongs to a face corner, not to a vertex. Faces, texture coordinates, groups
// and materials are not parsed.
#include "io/readers/readers.h"

#include <cmath>
#include <limits>

namespace featurelines::detail {

PointCloud read_obj(Input& in) {
  PointCloud cloud;
  std::vector<Vec3> normals;
  std::uint64_t faces = 0;
  std::vector<std::string_view> w;
  std::string_view line;
  auto numbers = [&](std::size_t first, float* out) {
    for (std::size_t t = first; t < w.size(); ++t) {
      float value = 0;
      const NumberProblem problem = parse_float(w[t], value);
      if (problem != NumberProblem::kNone) in.fail_line(number_message(problem, w[t]));
      if (t - first < 3) out[t - first] = value;
    }
  };
  while (in.next_line(line)) {
    // Only the keyword decides; a "v" line is split and checked, anything else skipped.
    std::size_t i = 0;
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t k = i;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t') ++k;
    const std::string_view keyword = line.substr(i, k - i);
    if (keyword == "v") {
      const std::size_t hash = line.find('#');
      split_words(hash == std::string_view::npos ? line : line.substr(0, hash), w);
      // x y z, x y z w, or x y z r g b (a common extension), x y z r g b a.
      if (w.size() != 4 && w.size() != 5 && w.size() != 7 && w.size() != 8)
        in.fail_line("a 'v' line needs x y z (optionally w, or r g b), found " +
                     std::to_string(w.size() - 1) + " values");
      if (cloud.points.size() == std::numeric_limits<std::uint32_t>::max())
        in.fail_line("more than 4294967295 vertices");
      float p[3] = {0, 0, 0};
      numbers(1, p);
      cloud.points.emplace_back(p[0], p[1], p[2]);
    } else if (keyword == "vn") {
      const std::size_t hash = line.find('#');
      split_words(hash == std::string_view::npos ? line : line.substr(0, hash), w);
      if (w.size() != 4)
        in.fail_line("a 'vn' line needs 3 values, found " + std::to_string(w.size() - 1));
      float n[3] = {0, 0, 0};
      numbers(1, n);
      normals.emplace_back(n[0], n[1], n[2]);
    } else if (keyword == "f") {
      ++faces;
    }
  }
  const bool use_normals = !normals.empty() && normals.size() == cloud.points.size() && faces == 0;
  cloud.description = "OBJ: " + std::to_string(cloud.points.size()) + " vertices ('v' lines)";
  if (use_normals) {
    cloud.normals = std::move(normals);
    cloud.description += " with normals (one 'vn' line each)";
  } else if (!normals.empty()) {
    cloud.description += "; " + std::to_string(normals.size()) + " 'vn' lines not used as normals (" +
                         (faces > 0 ? "they belong to face corners" : "not one per vertex") + ")";
  }
  if (faces > 0) cloud.description += "; " + std::to_string(faces) + " faces not read";
  return cloud;
}

}  // namespace featurelines::detail
