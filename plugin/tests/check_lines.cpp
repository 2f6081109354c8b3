// Test driver: checks feature lines written as OBJ ("v" and "l" lines) against a mesh's
// sharp edges, and optionally that they equal another OBJ (the command-line program's).
//
//   plugin_check_lines --mesh MESH --count N --lines LINES.obj [--same-as OTHER.obj]
//                      [--dihedral DEG] [--vertex-dihedral DEG] [--max-distance S]
//                      [--tau S] [--min-recall R] [--min-precision P]
//
// The geometric checks are those of the library's fandisk end-to-end tests
// (tests/test_end_to_end.cpp), in units of the mean sample spacing s = sqrt(area / N) of the
// N-point cloud the lines came from:
//   - recall: at least --min-recall (0.9) of the length of the sharp edges (dihedral angle
//     above --dihedral, 30 degrees) has a line within --tau (2) spacings;
//   - precision: at least --min-precision (0.95) of the lines' length lies within --tau
//     spacings of a crease with a dihedral angle above --vertex-dihedral (see below);
//   - every line vertex lies within --max-distance (2) spacings of a crease with a dihedral
//     angle above --vertex-dihedral (20 degrees): fandisk also has 22-23 degree facet
//     creases, which the detector rightly finds (its minimum crease angle is 21 degrees).
// Exit 0 when every check passes, 1 otherwise, 2 on usage.

#include <featurelines/pipeline.h>
#include <featurelines/tools/evaluation.h>
#include <featurelines/tools/sampling.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

struct ObjLines {
  std::vector<featurelines::Vec3> vertices;
  std::vector<std::pair<long, long>> edges;  // 0-based, in file order
};

// Reads the "v" and "l" records of an OBJ; "l a b c" is the polyline a-b, b-c. Other
// records (vn, vt, comments, faces) are ignored; a face in a lines file is an error.
ObjLines read_obj_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  ObjLines obj;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    auto where = [&] { return path + ":" + std::to_string(number) + ": "; };
    if (tag == "v") {
      float x, y, z;
      if (!(s >> x >> y >> z)) throw std::runtime_error(where() + "bad vertex: " + line);
      obj.vertices.emplace_back(x, y, z);
    } else if (tag == "l") {
      std::vector<long> ids;
      for (std::string item; s >> item;) {
        long i = std::stol(item.substr(0, item.find('/')));
        i = i > 0 ? i - 1 : long(obj.vertices.size()) + i;  // negative: relative
        if (i < 0 || i >= long(obj.vertices.size()))
          throw std::runtime_error(where() + "line index out of range: " + line);
        ids.push_back(i);
      }
      if (ids.size() < 2) throw std::runtime_error(where() + "line with one vertex: " + line);
      for (std::size_t k = 0; k + 1 < ids.size(); ++k) obj.edges.emplace_back(ids[k], ids[k + 1]);
    } else if (tag == "f") {
      throw std::runtime_error(where() + "a face in a lines file");
    }
  }
  return obj;
}

featurelines::LineMesh to_line_mesh(const ObjLines& obj) {
  featurelines::LineMesh mesh;
  std::vector<featurelines::LineMesh::VertexHandle> v;
  for (const auto& p : obj.vertices) v.push_back(mesh.add_vertex(p));
  for (const auto& [a, b] : obj.edges) mesh.new_edge(v[std::size_t(a)], v[std::size_t(b)]);
  return mesh;
}

// Same vertices in the same order (up to the print precision of the two writers) and the
// same set of edges, each as an unordered pair (the program writes one "l" per polyline,
// MeshLab one per edge, so the order differs).
bool same_lines(const ObjLines& a, const ObjLines& b, std::string& why) {
  if (a.vertices.size() != b.vertices.size()) {
    why = "vertex counts differ: " + std::to_string(a.vertices.size()) + " vs " +
          std::to_string(b.vertices.size());
    return false;
  }
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double x = a.vertices[i][c], y = b.vertices[i][c];
      if (std::fabs(x - y) > 2e-6 + 1e-6 * std::fabs(y)) {
        std::ostringstream s;
        s.precision(9);
        s << "vertex " << i + 1 << " differs: coordinate " << c << " is " << x << " vs " << y;
        why = s.str();
        return false;
      }
    }
  if (a.edges.size() != b.edges.size()) {
    why = "edge counts differ: " + std::to_string(a.edges.size()) + " vs " +
          std::to_string(b.edges.size());
    return false;
  }
  auto sorted_edges = [](std::vector<std::pair<long, long>> edges) {
    for (auto& e : edges)
      if (e.first > e.second) std::swap(e.first, e.second);
    std::sort(edges.begin(), edges.end());
    return edges;
  };
  const auto ea = sorted_edges({a.edges.begin(), a.edges.end()});
  const auto eb = sorted_edges({b.edges.begin(), b.edges.end()});
  for (std::size_t i = 0; i < ea.size(); ++i) {
    const auto e = ea[i], f = eb[i];
    if (e != f) {
      why = "edge " + std::to_string(i + 1) + " differs: " + std::to_string(e.first + 1) + "-" +
            std::to_string(e.second + 1) + " vs " + std::to_string(f.first + 1) + "-" +
            std::to_string(f.second + 1);
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh_path, lines_path, same_as;
  std::size_t count = 0;
  double dihedral = 30, vertex_dihedral = 20, max_distance = 2, tau = 2, min_recall = 0.9,
         min_precision = 0.95;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "missing value after " << arg << "\n";
      return 2;
    }
    const std::string value = argv[++i];
    if (arg == "--mesh") mesh_path = value;
    else if (arg == "--count") count = std::stoul(value);
    else if (arg == "--lines") lines_path = value;
    else if (arg == "--same-as") same_as = value;
    else if (arg == "--dihedral") dihedral = std::stod(value);
    else if (arg == "--vertex-dihedral") vertex_dihedral = std::stod(value);
    else if (arg == "--max-distance") max_distance = std::stod(value);
    else if (arg == "--tau") tau = std::stod(value);
    else if (arg == "--min-recall") min_recall = std::stod(value);
    else if (arg == "--min-precision") min_precision = std::stod(value);
    else {
      std::cerr << "unknown option " << arg << "\n";
      return 2;
    }
  }
  if (mesh_path.empty() || lines_path.empty() || count == 0) {
    std::cerr << "usage: " << argv[0]
              << " --mesh MESH --count N --lines LINES.obj [--same-as OTHER.obj]\n";
    return 2;
  }
  try {
    bool ok = true;
    const ObjLines obj = read_obj_lines(lines_path);
    std::cout << lines_path << ": " << obj.vertices.size() << " vertices, " << obj.edges.size()
              << " edges\n";
    if (!same_as.empty()) {
      std::string why;
      if (same_lines(obj, read_obj_lines(same_as), why)) {
        std::cout << "PASS same vertices and edges as " << same_as << "\n";
      } else {
        std::cout << "FAIL differs from " << same_as << ": " << why << "\n";
        ok = false;
      }
    }
    const auto mesh = featurelines::tools::read_triangle_mesh(mesh_path);
    const auto truth = featurelines::tools::sharp_edges_by_dihedral(mesh, dihedral);
    const auto creases = featurelines::tools::sharp_edges_by_dihedral(mesh, vertex_dihedral);
    const double spacing = featurelines::tools::mean_spacing(mesh, count);
    const featurelines::LineMesh lines = to_line_mesh(obj);
    if (obj.edges.empty()) {
      std::cout << "FAIL the file has no line edges\n";
      ok = false;
    }
    const double worst = featurelines::tools::max_vertex_distance(lines, creases);
    const auto score = featurelines::tools::score_lines(lines, truth, tau * spacing);
    const auto crease_score = featurelines::tools::score_lines(lines, creases, tau * spacing);
    std::cout << "sharp edges (dihedral > " << dihedral << " deg): " << truth.size()
              << "; creases (dihedral > " << vertex_dihedral << " deg): " << creases.size()
              << "; mean spacing " << spacing << "\n";
    const bool near = worst <= max_distance * spacing;
    const bool recalled = score.recall >= min_recall;
    const bool precise = crease_score.precision >= min_precision;
    std::cout << (near ? "PASS" : "FAIL") << " largest vertex distance to a crease > "
              << vertex_dihedral << " deg: " << worst / spacing << " spacings (limit "
              << max_distance << ")\n";
    std::cout << (recalled ? "PASS" : "FAIL") << " recall " << score.recall
              << " of the sharp edge length within " << tau << " spacings (limit " << min_recall
              << ")\n";
    std::cout << (precise ? "PASS" : "FAIL") << " precision " << crease_score.precision
              << " of the line length within " << tau << " spacings of a crease > "
              << vertex_dihedral << " deg (limit " << min_precision << "; "
              << score.precision << " against the sharp edges only); " << score.components << " components, "
              << score.open_ends << " open ends\n";
    ok = ok && near && recalled && precise;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
}
