// Triangle meshes, their sharp edges, and seeded area-uniform surface sampling.
#include "featurelines/tools/sampling.h"

#include "featurelines/errors.h"
#include "internal/splitmix64.h"
#include "vec3d.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

namespace featurelines::tools {
namespace {

// Twice the area vector of a triangle (its unnormalised normal).
Vec3d area_vector(const TriangleMesh& mesh, const std::array<Index, 3>& t) {
  const Vec3d a = to_d(mesh.vertices[t[0]]);
  return cross(sub(to_d(mesh.vertices[t[1]]), a), sub(to_d(mesh.vertices[t[2]]), a));
}

void check_indices(const TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles)
    for (Index i : t)
      if (i >= mesh.vertices.size())
        throw InvalidInput("triangle mesh: a triangle refers to vertex " + std::to_string(i) +
                           " of " + std::to_string(mesh.vertices.size()) + ".");
}

// xoshiro256** seeded through splitmix64: the same stream on every platform, unlike the
// std:: distributions whose algorithms are left to the implementation.
class Generator {
 public:
  explicit Generator(std::uint64_t seed) {
    detail::SplitMix64 seeder(seed);
    for (auto& s : state_) s = seeder.next();
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  /// Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Standard normal by Box-Muller (the second value of each pair is kept for the next call).
  double gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log(0) never happens
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * M_PI * u2;
    spare_ = r * std::sin(angle);
    has_spare_ = true;
    return r * std::cos(angle);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace

TriangleMesh read_triangle_mesh(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw IoError("cannot open '" + path + "' for reading.");
  }
  // TriMesh splits each polygon into a fan of triangles as it is added.
  OpenMesh::TriMesh_ArrayKernelT<> om;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(om, path, options))
    throw IoError("cannot read the triangle mesh '" + path + "'.");
  TriangleMesh mesh;
  mesh.vertices.reserve(om.n_vertices());
  for (auto v : om.vertices()) mesh.vertices.push_back(om.point(v));
  mesh.triangles.reserve(om.n_faces());
  for (auto f : om.faces()) {
    std::array<Index, 3> t{};
    int i = 0;
    for (auto v : om.fv_range(f)) {
      if (i < 3) t[i] = static_cast<Index>(v.idx());
      ++i;
    }
    if (i == 3) mesh.triangles.push_back(t);
  }
  return mesh;
}

double surface_area(const TriangleMesh& mesh) {
  check_indices(mesh);
  double area = 0;
  for (const auto& t : mesh.triangles) area += 0.5 * norm(area_vector(mesh, t));
  return area;
}

double bounding_box_diagonal(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3d lo = to_d(points[0]), hi = lo;
  for (const Vec3& p : points) {
    lo = {std::min(lo.x, double(p[0])), std::min(lo.y, double(p[1])), std::min(lo.z, double(p[2]))};
    hi = {std::max(hi.x, double(p[0])), std::max(hi.y, double(p[1])), std::max(hi.z, double(p[2]))};
  }
  return norm(sub(hi, lo));
}

std::vector<LineSegment> sharp_edges_by_dihedral(const TriangleMesh& mesh,
                                                 double min_angle_degrees) {
  check_indices(mesh);
  // Every (edge, face) incidence, sorted so that the faces of one edge are adjacent.
  std::vector<std::tuple<Index, Index, Index>> incidences;
  incidences.reserve(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3];
      incidences.emplace_back(std::min(a, b), std::max(a, b), static_cast<Index>(f));
    }
  }
  std::sort(incidences.begin(), incidences.end());

  const double cos_min = std::cos(min_angle_degrees * M_PI / 180.0);
  std::vector<LineSegment> sharp;
  for (std::size_t i = 0; i < incidences.size();) {
    std::size_t j = i;
    while (j < incidences.size() && std::get<0>(incidences[j]) == std::get<0>(incidences[i]) &&
           std::get<1>(incidences[j]) == std::get<1>(incidences[i]))
      ++j;
    const Index a = std::get<0>(incidences[i]), b = std::get<1>(incidences[i]);
    if (j - i == 2 && a != b) {  // borders and non-manifold edges are not creases
      const Vec3d n0 = area_vector(mesh, mesh.triangles[std::get<2>(incidences[i])]);
      const Vec3d n1 = area_vector(mesh, mesh.triangles[std::get<2>(incidences[i + 1])]);
      const double l0 = norm(n0), l1 = norm(n1);
      // A degenerate triangle has no normal, so its edges cannot be judged.
      if (l0 > 0 && l1 > 0 && dot(n0, n1) / (l0 * l1) < cos_min)
        sharp.push_back({mesh.vertices[a], mesh.vertices[b]});
    }
    i = j;
  }
  return sharp;
}

std::vector<LineSegment> read_fea(const std::string& path, const TriangleMesh& mesh) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot open '" + path + "' for reading.");
  long long count = -1;
  if (!(in >> count) || count < 0)
    throw IoError("'" + path + "': the first line must be the number of edges.");
  std::vector<LineSegment> segments;
  segments.reserve(static_cast<std::size_t>(std::min<long long>(count, 1 << 24)));
  for (long long k = 0; k < count; ++k) {
    long long i = -1, j = -1;
    if (!(in >> i >> j))
      throw IoError("'" + path + "': edge " + std::to_string(k + 1) + " of " +
                    std::to_string(count) + " is missing or malformed.");
    const auto n = static_cast<long long>(mesh.vertices.size());
    if (i < 0 || j < 0 || i >= n || j >= n)
      throw IoError("'" + path + "': edge " + std::to_string(k + 1) + " (" + std::to_string(i) +
                    " " + std::to_string(j) + ") refers to a vertex outside the mesh's " +
                    std::to_string(n) + ".");
    segments.push_back({mesh.vertices[i], mesh.vertices[j]});
  }
  return segments;
}

std::vector<Vec3> sample_surface(const TriangleMesh& mesh, std::size_t count,
                                 std::uint64_t seed, double noise_fraction) {
  check_indices(mesh);
  if (!(noise_fraction >= 0))
    throw InvalidInput("sample_surface: the noise fraction must be >= 0.");
  if (count == 0) return {};
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    total += 0.5 * norm(area_vector(mesh, mesh.triangles[f]));
    cumulative[f] = total;
  }
  if (!(total > 0)) throw InvalidInput("sample_surface: the mesh has no area.");
  const double sigma = noise_fraction * bounding_box_diagonal(mesh.vertices);

  Generator rng(seed);
  std::vector<Vec3> samples;
  samples.reserve(count);
  for (std::size_t s = 0; s < count; ++s) {
    // The triangle whose cumulative-area interval holds the draw; zero-area triangles have
    // an empty interval and are never picked.
    const double u = rng.uniform() * total;
    std::size_t f = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    f = std::min(f, cumulative.size() - 1);
    const auto& t = mesh.triangles[f];
    // Uniform in the triangle: the square-root warp of the unit square.
    const double r1 = std::sqrt(rng.uniform());
    const double r2 = rng.uniform();
    const double wa = 1.0 - r1, wb = r1 * (1.0 - r2), wc = r1 * r2;
    const Vec3d a = to_d(mesh.vertices[t[0]]), b = to_d(mesh.vertices[t[1]]),
                c = to_d(mesh.vertices[t[2]]);
    Vec3d p{wa * a.x + wb * b.x + wc * c.x, wa * a.y + wb * b.y + wc * c.y,
            wa * a.z + wb * b.z + wc * c.z};
    if (sigma > 0) {
      p.x += sigma * rng.gaussian();
      p.y += sigma * rng.gaussian();
      p.z += sigma * rng.gaussian();
    }
    samples.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y),
                         static_cast<float>(p.z));
  }
  return samples;
}

double mean_spacing(const TriangleMesh& mesh, std::size_t count) {
  if (count == 0) throw InvalidInput("mean_spacing: the count must be positive.");
  return std::sqrt(surface_area(mesh) / static_cast<double>(count));
}

}  // namespace featurelines::tools
