// The benchmark's cases. How: the project's tools sample the surfaces and find the sharp
// edges; this file adds the models of the shared data folder, the given point clouds, and
// the closed-loop truth (patch boundary loops).
#include "cases.h"
#include "kdtree.h"

#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace featurelines::bench {
namespace {

// ---------------------------------------------------------------------------------------
// Small helpers.

std::string normalise_name(std::string s) {
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == ' ' || c == '-') c = '_';
  }
  return s;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

struct Box {
  Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  void add(const Vec3& p) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  double diagonal() const { return (hi - lo).norm(); }
};

Box box_of(const std::vector<Vec3>& points) {
  Box b;
  for (const Vec3& p : points) b.add(p);
  return b;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const OpenMesh::Vec3d pd(p[0], p[1], p[2]), ad(a[0], a[1], a[2]), bd(b[0], b[1], b[2]);
  const OpenMesh::Vec3d ab = bd - ad;
  const double len2 = ab.sqrnorm();
  double t = len2 > 0 ? OpenMesh::dot(pd - ad, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (pd - (ad + t * ab)).norm();
}

// A uniform grid over segments, for "is this point within eps of a truth segment".
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<tools::LineSegment>& segments, double cell, double eps)
      : segments_(segments), cell_(cell), eps_(eps) {
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const auto& s = segments[i];
      std::array<long, 3> lo, hi;
      for (int d = 0; d < 3; ++d) {
        lo[d] = key1(std::min(s.a[d], s.b[d]) - eps);
        hi[d] = key1(std::max(s.a[d], s.b[d]) + eps);
      }
      for (long x = lo[0]; x <= hi[0]; ++x)
        for (long y = lo[1]; y <= hi[1]; ++y)
          for (long z = lo[2]; z <= hi[2]; ++z) cells_[key3(x, y, z)].push_back(i);
    }
  }
  bool near(const Vec3& p) const {
    auto it = cells_.find(key3(key1(p[0]), key1(p[1]), key1(p[2])));
    if (it == cells_.end()) return false;
    for (std::size_t i : it->second)
      if (point_segment_distance(p, segments_[i].a, segments_[i].b) <= eps_) return true;
    return false;
  }

 private:
  long key1(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::uint64_t key3(long x, long y, long z) {
    const auto u = [](long v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return (u(x) << 42) | (u(y) << 21) | u(z);
  }
  const std::vector<tools::LineSegment>& segments_;
  double cell_, eps_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};


// ---------------------------------------------------------------------------------------
// The cases.

struct MeshModel {
  const char* name;
  const char* file;
  const char* fea;  // nullptr: truth = dihedral > 30 degrees
  const char* origin;
};

const MeshModel kMeshModels[] = {
    {"fandisk", "fandisk_pmp.off", nullptr, "fandisk (Hoppe), pmp-library"},
    {"block", "block_vhacd.off", nullptr, "the block CAD part, v-hacd"},
    {"chamfer_cube", "chamfer_cube_pmp.off", nullptr, "cube with 45 deg chamfers, pmp-library"},
    {"rocker_arm", "rocker_arm_ajacobson.obj", nullptr,
     "rocker arm (mostly filleted), common-3d-test-models"},
    {"abc6", "abc_00000006_trimesh.obj", "abc_00000006_sharp_edges.fea", "ABC model 6, NH-Rep"},
    {"abc7974", "abc_00007974_5_nhrep.obj", "abc_00007974_5_nhrep.fea",
     "ABC model 7974 (split mesh), NH-Rep"},
};
// The curved set (issue 11): ABC models with curved, filleted and freeform surfaces; the
// .fea holds their `sharp: true` curves only (fillet rims are `sharp: false`).
const MeshModel kCurvedModels[] = {
    {"abc49", "abc_00000049_trimesh.obj", "abc_00000049_sharp_edges.fea", "ABC model 49 (cones, threads, chamfers)"},
    {"abc58", "abc_00000058_trimesh.obj", "abc_00000058_sharp_edges.fea", "ABC model 58 (cones, torus and sphere blends)"},
    {"abc2300", "abc_00002300_trimesh.obj", "abc_00002300_sharp_edges.fea", "ABC model 2300 (coarse torus/cylinder fillets)"},
    {"abc3477", "abc_00003477_trimesh.obj", "abc_00003477_sharp_edges.fea", "ABC model 3477 (mostly smooth)"},
    {"abc7681", "abc_00007681_trimesh.obj", "abc_00007681_sharp_edges.fea", "ABC model 7681 (planes, cylinders, B-splines, tori, spheres)"},
    {"abc8053", "abc_00008053_trimesh.obj", "abc_00008053_sharp_edges.fea", "ABC model 8053 (B-spline patches)"},
};
constexpr const char* kBlockPoints = "block_points25k";
constexpr const char* kPcednet = "pcednet0134";
constexpr double kDihedralDegrees = 30.0;

std::vector<std::string> shape_names(const std::vector<tools::Shape>& shapes) {
  std::vector<std::string> names;
  for (const auto& s : shapes) names.push_back(normalise_name(s.name));
  return names;
}

// Exact-position welding key of a mesh vertex.
std::array<std::uint32_t, 3> weld_key(const Vec3& p) {
  std::array<std::uint32_t, 3> k;
  for (int i = 0; i < 3; ++i) {
    float v = p[i] == 0.0f ? 0.0f : p[i];  // -0 and +0 weld
    std::memcpy(&k[i], &v, sizeof v);
  }
  return k;
}

void finish_mesh_case(Case& c, double loop_eps_relative) {
  c.area = tools::surface_area(c.mesh);
  const double diag = tools::bounding_box_diagonal(c.mesh.vertices);
  c.closed_loops = closed_loops_of_patches(c.mesh, c.truth, loop_eps_relative * diag);
}

}  // namespace

std::vector<std::string> all_case_names() {
  std::vector<std::string> names = shape_names(tools::all_shapes());
  for (const auto& m : kMeshModels) names.push_back(m.name);
  names.push_back(kBlockPoints);
  names.push_back(kPcednet);
  for (const auto& n : shape_names(tools::curved_shapes())) names.push_back(n);
  for (const auto& m : kCurvedModels) names.push_back(m.name);
  for (const auto& n : shape_names(tools::smooth_shapes())) names.push_back(n);
  return names;
}

std::vector<Case> make_cases(const std::vector<std::string>& wanted,
                             const std::string& data_dir, std::size_t default_size) {
  const std::vector<tools::Shape> shapes = tools::all_shapes();
  const std::vector<std::string> snames = shape_names(shapes);
  const std::vector<std::string> all = all_case_names();
  for (const auto& w : wanted)
    if (std::find(all.begin(), all.end(), w) == all.end())
      throw std::runtime_error("unknown case '" + w + "'");
  const auto want = [&](const std::string& n) {
    return wanted.empty() || std::find(wanted.begin(), wanted.end(), n) != wanted.end();
  };
  const std::string dir = data_dir + "/";

  std::vector<Case> cases;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (!want(snames[i])) continue;
    Case c;
    c.name = snames[i];
    c.description = "project shape '" + shapes[i].name + "', truth = its sharp curves";
    c.mesh = shapes[i].mesh;
    c.truth = tools::sharp_segments(shapes[i]);
    c.sizes = {default_size};
    // The shapes' sharp curves run along their mesh edges: "on the truth" is a match to
    // float precision (a looser tolerance would take the long edge of a sliver triangle
    // beside a crease for the crease).
    finish_mesh_case(c, 1e-6);
    cases.push_back(std::move(c));
  }
  for (const auto& m : kMeshModels) {
    if (!want(m.name)) continue;
    Case c;
    c.name = m.name;
    c.mesh = tools::read_triangle_mesh(dir + m.file);
    if (m.fea) {
      c.truth = tools::read_fea(dir + m.fea, c.mesh);
      c.description = std::string(m.origin) + "; truth = " + m.fea;
    } else {
      c.truth = tools::sharp_edges_by_dihedral(c.mesh, kDihedralDegrees);
      c.description = std::string(m.origin) + "; truth = mesh edges with dihedral > 30 deg";
    }
    c.sizes = {default_size};
    if (c.name == "fandisk") c.clean_only_sizes = {5000, 100000};
    finish_mesh_case(c, 1e-6);  // truth segments are mesh edges: essentially exact
    cases.push_back(std::move(c));
  }
  if (want(kBlockPoints)) {
    Case c;
    c.name = kBlockPoints;
    c.given_points = read_obj_vertices(dir + "block_points25k_stotko.obj");
    c.mesh = tools::read_triangle_mesh(dir + "block_vhacd.off");
    c.truth = tools::sharp_edges_by_dihedral(c.mesh, kDihedralDegrees);
    c.description =
        "given cloud of 25k points (incomplete-gamma-kernels); truth = block_vhacd.off "
        "edges with dihedral > 30 deg";
    finish_mesh_case(c, 1e-6);
    // The cloud must lie on the same object, in the same frame, as the mesh.
    const Box bp = box_of(c.given_points), bm = box_of(c.mesh.vertices);
    const double diag = bm.diagonal();
    const double offset = std::max((bp.lo - bm.lo).norm(), (bp.hi - bm.hi).norm());
    if (offset > 0.02 * diag)
      throw std::runtime_error("block_points25k: its bounding box differs from the block "
                               "mesh's by " + std::to_string(offset / diag * 100) +
                               "% of the diagonal");
    std::ostringstream notes;
    notes << "bounding boxes of cloud and block mesh agree within "
          << offset / diag * 100 << "% of the diagonal; spacing from the mesh area ("
          << std::sqrt(c.area / c.given_points.size()) << "), estimated from the points "
          << std::sqrt(estimate_area(c.given_points) / c.given_points.size());
    c.notes = notes.str();
    c.sizes = {c.given_points.size()};
    cases.push_back(std::move(c));
  }
  if (want(kPcednet)) {
    Case c;
    c.name = kPcednet;
    c.given_points =
        read_ply_labelled(dir + "pcednet_abc0134_gt.ply", 168, 0, 0, c.truth_points);
    c.area = estimate_area(c.given_points);
    c.description =
        "given cloud (PCEDNet ABC 0134) with per-point labels; truth = the points coloured "
        "(168,0,0): recall = share of labelled points with output within tau, precision = "
        "share of output within tau of a labelled point; spacing from an area estimated "
        "from the points (16 nearest neighbours)";
    std::ostringstream notes;
    notes << c.truth_points.size() << " labelled sharp points of " << c.given_points.size();
    c.notes = notes.str();
    c.sizes = {c.given_points.size()};
    cases.push_back(std::move(c));
  }
  // The curved set: the project's curved shapes, then the ABC models.
  for (const auto& shape : tools::curved_shapes()) {
    const std::string name = normalise_name(shape.name);
    if (!want(name)) continue;
    Case c;
    c.name = name;
    c.set = "curved";
    c.description = "project shape '" + shape.name + "', truth = its sharp curves";
    c.mesh = shape.mesh;
    c.truth = tools::sharp_segments(shape);
    c.sizes = {default_size};
    finish_mesh_case(c, 1e-6);
    cases.push_back(std::move(c));
  }
  for (const auto& m : kCurvedModels) {
    if (!want(m.name)) continue;
    Case c;
    c.name = m.name;
    c.set = "curved";
    c.mesh = tools::read_triangle_mesh(dir + m.file);
    c.truth = tools::read_fea(dir + m.fea, c.mesh);
    c.description = std::string(m.origin) + "; truth = " + m.fea + " (sharp: true curves)";
    c.sizes = {default_size};
    finish_mesh_case(c, 1e-6);
    cases.push_back(std::move(c));
  }
  // The smooth controls: no truth; any line is false.
  for (const auto& shape : tools::smooth_shapes()) {
    const std::string name = normalise_name(shape.name);
    if (!want(name)) continue;
    Case c;
    c.name = name;
    c.set = "smooth";
    c.description = "project shape '" + shape.name + "', smooth: no sharp curve, score = "
                    "total line length / bounding-box diagonal";
    c.mesh = shape.mesh;
    c.sizes = {default_size};
    c.area = tools::surface_area(c.mesh);
    cases.push_back(std::move(c));
  }
  return cases;
}

Cloud make_cloud(const Case& c, std::size_t case_index, std::size_t size, double noise,
                 bool main_suite) {
  Cloud cloud;
  cloud.case_index = case_index;
  cloud.size = size;
  cloud.noise = noise;
  cloud.main_suite = main_suite;
  const std::uint64_t seed = fnv1a(c.name) ^ (static_cast<std::uint64_t>(size) * 0x9E3779B97F4A7C15ull) ^
                             static_cast<std::uint64_t>(std::llround(noise * 1e6)) * 0xC2B2AE3D27D4EB4Full;
  if (c.given_points.empty()) {
    cloud.points = tools::sample_surface(c.mesh, size, seed, noise);
  } else {
    cloud.points = c.given_points;
    cloud.size = cloud.points.size();
    if (noise > 0) {
      const double sigma = noise * box_of(cloud.points).diagonal();
      std::mt19937_64 rng(seed);
      std::normal_distribution<double> gauss(0.0, sigma);
      for (Vec3& p : cloud.points)
        for (int d = 0; d < 3; ++d) p[d] = static_cast<float>(p[d] + gauss(rng));
    }
  }
  cloud.spacing = std::sqrt(c.area / static_cast<double>(cloud.size));
  cloud.tau = 2.0 * cloud.spacing;
  return cloud;
}

std::vector<std::vector<Vec3>> closed_loops_of_patches(
    const tools::TriangleMesh& mesh, const std::vector<tools::LineSegment>& truth,
    double eps) {
  if (mesh.triangles.empty() || truth.empty()) return {};
  // Weld coincident vertices (split meshes, per-face vertices).
  std::map<std::array<std::uint32_t, 3>, Index> welded;
  std::vector<Index> id(mesh.vertices.size());
  std::vector<Vec3> pos;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    auto [it, inserted] = welded.emplace(weld_key(mesh.vertices[i]), static_cast<Index>(pos.size()));
    if (inserted) pos.push_back(mesh.vertices[i]);
    id[i] = it->second;
  }
  // Edges and their faces.
  const auto edge_key = [](Index a, Index b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> edge_faces;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      const Index a = id[mesh.triangles[f][j]], b = id[mesh.triangles[f][(j + 1) % 3]];
      if (a != b) edge_faces[edge_key(a, b)].push_back(f);
    }
  // Which edges lie on the truth.
  const double diag = tools::bounding_box_diagonal(pos);
  SegmentGrid grid(truth, std::max(diag / 128.0, 4 * eps), eps);
  std::unordered_map<std::uint64_t, bool> on_truth;
  for (const auto& [key, faces] : edge_faces) {
    const Vec3 &a = pos[key >> 32], &b = pos[key & 0xFFFFFFFFu];
    on_truth[key] = grid.near(a) && grid.near(b) && grid.near((a + b) * 0.5f);
  }
  // Patches: faces joined across edges off the truth.
  UnionFind patches(mesh.triangles.size());
  for (const auto& [key, faces] : edge_faces)
    if (!on_truth[key])
      for (std::size_t i = 1; i < faces.size(); ++i) patches.unite(faces[0], faces[i]);
  // Per patch, its boundary edges on the truth (an edge with the same patch on every side
  // is a dangling sharp edge inside the patch: not a boundary).
  std::map<std::size_t, std::vector<std::uint64_t>> boundary;
  for (const auto& [key, faces] : edge_faces) {
    if (!on_truth[key]) continue;
    std::vector<std::size_t> ps;
    for (std::size_t f : faces) ps.push_back(patches.find(f));
    std::sort(ps.begin(), ps.end());
    ps.erase(std::unique(ps.begin(), ps.end()), ps.end());
    if (ps.size() == 1 && faces.size() > 1) continue;
    for (std::size_t p : ps) boundary[p].push_back(key);
  }
  // Chain each patch's boundary into cycles: components whose vertices all have degree 2.
  std::vector<std::vector<Vec3>> loops;
  std::vector<std::vector<std::uint64_t>> seen;  // sorted edge sets, to drop duplicates
  for (auto& [patch, edges] : boundary) {
    std::unordered_map<Index, std::vector<Index>> adj;
    for (std::uint64_t k : edges) {
      const Index a = static_cast<Index>(k >> 32), b = static_cast<Index>(k & 0xFFFFFFFFu);
      adj[a].push_back(b);
      adj[b].push_back(a);
    }
    std::unordered_map<Index, bool> visited;
    for (const auto& [start, nb] : adj) {
      if (visited[start]) continue;
      // Collect the component.
      std::vector<Index> comp{start}, stack{start};
      visited[start] = true;
      bool all_degree_two = true;
      while (!stack.empty()) {
        const Index v = stack.back();
        stack.pop_back();
        if (adj[v].size() != 2) all_degree_two = false;
        for (Index w : adj[v])
          if (!visited[w]) {
            visited[w] = true;
            comp.push_back(w);
            stack.push_back(w);
          }
      }
      if (!all_degree_two || comp.size() < 3) continue;
      // Walk the cycle.
      std::vector<Vec3> loop{pos[start]};
      std::vector<std::uint64_t> keys;
      Index prev = start, cur = adj[start][0];
      keys.push_back(edge_key(prev, cur));
      while (cur != start) {
        loop.push_back(pos[cur]);
        const Index next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        prev = cur;
        cur = next;
        keys.push_back(edge_key(prev, cur));
      }
      loop.push_back(pos[start]);
      std::sort(keys.begin(), keys.end());
      if (std::find(seen.begin(), seen.end(), keys) != seen.end()) continue;
      seen.push_back(keys);
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

double estimate_area(const std::vector<Vec3>& points, int k) {
  if (points.size() <= static_cast<std::size_t>(k)) return 0;
  CloudAdaptor adaptor{points};
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  std::vector<std::uint32_t> idx(k + 1);
  std::vector<float> d2(k + 1);
  double sum = 0;
  for (const Vec3& p : points) {
    const std::size_t n = tree.knnSearch(p.data(), k + 1, idx.data(), d2.data());
    sum += M_PI * d2[n - 1] / k;  // the query point itself is the first neighbour
  }
  return sum;  // N x mean(pi r_k^2 / k)
}

std::vector<Vec3> read_obj_vertices(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<Vec3> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != 'v' || line[1] != ' ') continue;
    std::istringstream s(line.substr(2));
    float x, y, z;
    if (!(s >> x >> y >> z)) throw std::runtime_error("bad vertex line in " + path);
    points.emplace_back(x, y, z);
  }
  if (points.empty()) throw std::runtime_error("no vertices in " + path);
  return points;
}

std::vector<Vec3> read_ply_labelled(const std::string& path, int red, int green, int blue,
                                    std::vector<Vec3>& labelled) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::size_t count = 0;
  bool binary_le = false;
  struct Property {
    std::string name;
    int bytes;
    bool is_float;
  };
  std::vector<Property> props;
  bool in_vertex = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "format") {
      std::string f;
      s >> f;
      binary_le = f == "binary_little_endian";
    } else if (word == "element") {
      std::string what;
      s >> what;
      in_vertex = what == "vertex";
      if (in_vertex) s >> count;
    } else if (word == "property" && in_vertex) {
      std::string type, name;
      s >> type >> name;
      if (type == "list") throw std::runtime_error("list property on vertices in " + path);
      const int bytes = (type == "float" || type == "float32" || type == "int" ||
                         type == "uint" || type == "int32" || type == "uint32")
                            ? 4
                        : (type == "double" || type == "float64") ? 8
                        : (type == "short" || type == "ushort" || type == "int16" ||
                           type == "uint16")
                            ? 2
                            : 1;
      props.push_back({name, bytes, type == "float" || type == "float32" ||
                                        type == "double" || type == "float64"});
    } else if (word == "end_header") {
      break;
    }
  }
  if (!binary_le) throw std::runtime_error("only binary little-endian PLY is read: " + path);
  std::size_t stride = 0;
  std::map<std::string, std::size_t> offset;
  for (const auto& p : props) {
    offset[p.name] = stride;
    stride += p.bytes;
  }
  for (const char* need : {"x", "y", "z", "red", "green", "blue"})
    if (!offset.count(need)) throw std::runtime_error(std::string("no '") + need + "' in " + path);
  for (const auto& p : props)
    if ((p.name == "x" || p.name == "y" || p.name == "z") && (p.bytes != 4 || !p.is_float))
      throw std::runtime_error("coordinates must be float in " + path);
  std::vector<char> record(stride);
  std::vector<Vec3> points;
  points.reserve(count);
  labelled.clear();
  for (std::size_t i = 0; i < count; ++i) {
    if (!in.read(record.data(), static_cast<std::streamsize>(stride)))
      throw std::runtime_error("truncated " + path);
    Vec3 p;
    for (int d = 0; d < 3; ++d) std::memcpy(&p[d], &record[offset[std::string(1, "xyz"[d])]], 4);
    const auto uc = [&](const char* n) {
      return static_cast<int>(static_cast<unsigned char>(record[offset[n]]));
    };
    points.push_back(p);
    if (uc("red") == red && uc("green") == green && uc("blue") == blue) labelled.push_back(p);
  }
  return points;
}

}  // namespace featurelines::bench
