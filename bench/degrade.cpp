// Scanner-like degradations and truth-free checks (see degrade.h).
#include "degrade.h"

#include "kdtree.h"

#include "featurelines/tools/evaluation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace featurelines::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 unit(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return Vec3(float(x / n), float(y / n), float(z / n));
}

struct Bounds {
  Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  void add(const Vec3& p) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  double diagonal() const { return (hi - lo).norm(); }
};

Bounds bounds_of(const std::vector<Vec3>& points) {
  Bounds b;
  for (const Vec3& p : points) b.add(p);
  return b;
}

// k nearest neighbours (the query point itself excluded when it is in the cloud).
struct Neighbors {
  const std::vector<Vec3>& points;
  CloudAdaptor adaptor{points};
  KdTree tree{3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)};
  explicit Neighbors(const std::vector<Vec3>& p) : points(p) { tree.buildIndex(); }
  std::size_t knn(const Vec3& q, std::size_t k, std::uint32_t* idx, float* d2) const {
    return tree.knnSearch(q.data(), k, idx, d2);
  }
  double nearest_distance(const Vec3& q, std::uint32_t* which = nullptr) const {
    std::uint32_t i = 0;
    float d2 = 0;
    tree.knnSearch(q.data(), 1, &i, &d2);
    if (which) *which = i;
    return std::sqrt(double(d2));
  }
};

}  // namespace

std::vector<Degradation> all_degradations() {
  return {Degradation::density, Degradation::holes, Degradation::stripes,
          Degradation::outliers, Degradation::mix};
}

const char* degradation_name(Degradation d) {
  switch (d) {
    case Degradation::density: return "density8:1";
    case Degradation::holes: return "holes";
    case Degradation::stripes: return "stripes";
    case Degradation::outliers: return "outliers1%";
    case Degradation::mix: return "mix+noise";
  }
  return "?";
}

DegradedCloud degrade(const tools::TriangleMesh& mesh, const std::vector<tools::LineSegment>& truth,
                      std::size_t size, Degradation d, std::uint64_t seed) {
  const bool density = d == Degradation::density || d == Degradation::mix;
  const bool holes = d == Degradation::holes || d == Degradation::mix;
  const bool stripes = d == Degradation::stripes || d == Degradation::mix;
  const bool outliers = d == Degradation::outliers || d == Degradation::mix;
  const double noise = d == Degradation::mix ? 0.001 : 0.0;

  const double area = tools::surface_area(mesh);
  const double s0 = std::sqrt(area / double(size));
  const Bounds box = bounds_of(mesh.vertices);
  const double diag = box.diagonal();

  // Oversample uniformly, weigh every sample by what the scanner keeps of it, then keep
  // each with probability proportional to its weight so that about `size` remain.
  double over = 1.0;
  if (density) over *= 3.0;
  if (holes) over *= 1.6;
  // Slabs of width w every h along one direction: sample lines h apart (the gap between
  // them h - w = 2.25 mean spacings), 2.5 times as dense along them as the mean spacing.
  const double h = 2.5 * s0, w = 0.25 * s0;
  if (stripes) over *= 1.2 * h / w;
  const std::vector<Vec3> dense =
      tools::sample_surface(mesh, std::size_t(double(size) * over), seed, 0.0);

  std::mt19937_64 rng(seed ^ 0x5DEECE66Dull);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> weight(dense.size(), 1.0);
  if (density) {
    const Vec3 u = unit(1.0, 0.6, 0.3);
    float tmin = 1e30f, tmax = -1e30f;
    for (const Vec3& p : dense) {
      tmin = std::min(tmin, (p | u));
      tmax = std::max(tmax, (p | u));
    }
    for (std::size_t i = 0; i < dense.size(); ++i)
      weight[i] *= std::pow(8.0, -double((dense[i] | u) - tmin) / std::max(1e-30f, tmax - tmin));
  }
  if (holes) {
    std::vector<Vec3> centres;
    for (int b = 0; b < 6; ++b) centres.push_back(dense[std::size_t(uniform(rng) * dense.size()) % dense.size()]);
    const double r = 0.06 * diag;
    for (std::size_t i = 0; i < dense.size(); ++i)
      for (const Vec3& c : centres)
        if ((dense[i] - c).norm() < r) weight[i] = 0;
  }
  if (stripes) {
    const Vec3 v = unit(0.3, 1.0, 0.45);
    for (std::size_t i = 0; i < dense.size(); ++i) {
      const double t = double(dense[i] | v) / h;
      if ((t - std::floor(t)) * h >= w) weight[i] = 0;
    }
  }
  double total = 0;
  for (double x : weight) total += x;
  const double scale = total > 0 ? std::min(1.0, double(size) / total) : 0.0;

  DegradedCloud out;
  std::vector<Vec3> surface;
  for (std::size_t i = 0; i < dense.size(); ++i)
    if (uniform(rng) < scale * weight[i]) surface.push_back(dense[i]);
  out.spacing = std::sqrt(area / double(std::max<std::size_t>(1, surface.size())));

  // The truth that is still sampled: pieces of at most half a spacing, kept when a
  // surface point lies within 3 spacings (before noise).
  {
    const Neighbors nn(surface);
    for (const auto& seg : truth) {
      const double len = (seg.b - seg.a).norm();
      const int pieces = std::max(1, int(std::ceil(len / (0.5 * out.spacing))));
      for (int j = 0; j < pieces; ++j) {
        const Vec3 a = seg.a + (seg.b - seg.a) * (float(j) / pieces);
        const Vec3 b = seg.a + (seg.b - seg.a) * (float(j + 1) / pieces);
        if (nn.nearest_distance((a + b) * 0.5f) <= 3.0 * out.spacing) {
          if (!out.truth.empty() && pieces > 1 && j > 0 && out.truth.back().b == a)
            out.truth.back().b = b;  // keep long runs as one segment
          else
            out.truth.push_back({a, b});
        }
      }
    }
  }

  if (noise > 0) {
    std::normal_distribution<double> gauss(0.0, noise * diag);
    for (Vec3& p : surface)
      for (int k = 0; k < 3; ++k) p[k] = float(p[k] + gauss(rng));
  }
  out.points = std::move(surface);
  if (outliers) {
    out.outlier_count = std::size_t(std::llround(0.01 * double(out.points.size())));
    for (std::size_t i = 0; i < out.outlier_count; ++i) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = float(box.lo[k] + uniform(rng) * (box.hi[k] - box.lo[k]));
      out.points.push_back(p);
    }
    // The stray returns come in scan order, not after the surface.
    for (std::size_t i = out.points.size() - 1; i > 0; --i)
      std::swap(out.points[i], out.points[std::size_t(uniform(rng) * double(i + 1)) % (i + 1)]);
  }
  return out;
}

TruthFreeChecks check_without_truth(const std::vector<Vec3>& points, const LineMesh& lines) {
  TruthFreeChecks c;
  const Neighbors nn(points);
  const std::size_t n = points.size();
  // Local spacing from the 8 nearest neighbours: pi r_8^2 x density = 8.
  constexpr std::size_t kSpacing = 9, kBorder = 17;
  std::vector<double> spacing(n);
  std::vector<char> border(n, 0);
  std::vector<std::uint32_t> idx(kBorder);
  std::vector<float> d2(kBorder);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t got = nn.knn(points[i], kBorder, idx.data(), d2.data());
    spacing[i] = std::sqrt(double(d2[std::min(got, kSpacing) - 1])) * std::sqrt(kPi / 8.0);
    // Border: the neighbours projected into their least-squares plane leave an angular
    // gap wider than 100 degrees.
    Vec3 mean(0, 0, 0);
    for (std::size_t j = 0; j < got; ++j) mean += points[idx[j]];
    mean /= float(got);
    double cov[3][3] = {};
    for (std::size_t j = 0; j < got; ++j) {
      const Vec3 q = points[idx[j]] - mean;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) cov[a][b] += double(q[a]) * q[b];
    }
    // Normal by inverse power iteration would need a solve; use the cross product of the
    // two largest directions from power iterations instead (enough for a check).
    Vec3 e1(1, 0.3f, 0.1f);
    for (int it = 0; it < 20; ++it) {
      Vec3 x(0, 0, 0);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) x[a] += float(cov[a][b] * e1[b]);
      const float len = x.norm();
      if (len <= 0) break;
      e1 = x / len;
    }
    Vec3 e2 = (std::abs(e1[0]) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0));
    for (int it = 0; it < 20; ++it) {
      e2 -= e1 * (e2 | e1);
      Vec3 x(0, 0, 0);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) x[a] += float(cov[a][b] * e2[b]);
      x -= e1 * (x | e1);
      const float len = x.norm();
      if (len <= 0) break;
      e2 = x / len;
    }
    std::vector<double> angle;
    for (std::size_t j = 0; j < got; ++j) {
      if (idx[j] == i) continue;
      const Vec3 q = points[idx[j]] - points[i];
      angle.push_back(std::atan2(double(q | e2), double(q | e1)));
    }
    std::sort(angle.begin(), angle.end());
    double gap = angle.empty() ? 2 * kPi : angle.front() + 2 * kPi - angle.back();
    for (std::size_t j = 1; j < angle.size(); ++j) gap = std::max(gap, angle[j] - angle[j - 1]);
    border[i] = gap > 100.0 * kPi / 180.0;
  }
  std::vector<double> sorted = spacing;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  c.median_spacing = sorted.empty() ? 0 : sorted[sorted.size() / 2];
  std::vector<Vec3> border_points;
  std::vector<double> border_spacing;
  for (std::size_t i = 0; i < n; ++i)
    if (border[i]) {
      border_points.push_back(points[i]);
      border_spacing.push_back(spacing[i]);
    }
  const Neighbors border_nn(border_points.empty() ? points : border_points);

  c.line_vertices = lines.n_vertices();
  c.line_edges = lines.n_edges();
  std::vector<int> degree(lines.n_vertices(), 0);
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    const auto va = lines.from_vertex_handle(h), vb = lines.to_vertex_handle(h);
    ++degree[va.idx()];
    ++degree[vb.idx()];
    const Vec3 a = lines.point(va), b = lines.point(vb);
    std::uint32_t ia = 0, ib = 0;
    nn.nearest_distance(a, &ia);
    nn.nearest_distance(b, &ib);
    const double local = std::max(spacing[ia], spacing[ib]);
    const double len = (b - a).norm();
    c.longest_edge_spacings = std::max(c.longest_edge_spacings, len / local);
    bool bridge = len > 4.0 * local;
    const int steps = std::max(1, int(std::ceil(len / (0.25 * c.median_spacing))));
    for (int s = 0; s < steps; ++s) {
      const Vec3 q = a + (b - a) * ((float(s) + 0.5f) / float(steps));
      std::uint32_t iq = 0;
      const double dq = nn.nearest_distance(q, &iq);
      if (dq > 2.0 * spacing[iq]) bridge = true;
      if (!border_points.empty()) {
        std::uint32_t ib2 = 0;
        const double db = border_nn.nearest_distance(q, &ib2);
        if (db <= 2.0 * border_spacing[ib2]) c.border_length += len / steps;
      }
    }
    c.line_length += len;
    c.bridges += bridge ? 1 : 0;
  }
  for (int dg : degree) c.open_ends += dg == 1 ? 1 : 0;
  if (c.median_spacing > 0) {
    c.line_length /= c.median_spacing;
    c.border_length /= c.median_spacing;
  }
  return c;
}

RigidMotion make_rigid_motion(const std::vector<Vec3>& points) {
  RigidMotion m{};
  const Bounds b = bounds_of(points);
  const double diag = b.diagonal();
  const double angle = 37.0 * kPi / 180.0, c = std::cos(angle), s = std::sin(angle);
  const double n = std::sqrt(14.0), x = 1 / n, y = 2 / n, z = 3 / n;
  const double r[3][3] = {{c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s},
                          {y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s},
                          {z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.rotation[i][j] = r[i][j];
  const double t[3] = {3 * diag * 0.6, -3 * diag * 0.48, 3 * diag * 0.64};
  for (int i = 0; i < 3; ++i) m.translation[i] = t[i];
  return m;
}

Vec3 RigidMotion::apply(const Vec3& p) const {
  Vec3 q;
  for (int i = 0; i < 3; ++i)
    q[i] = float(rotation[i][0] * p[0] + rotation[i][1] * p[1] + rotation[i][2] * p[2] +
                 translation[i]);
  return q;
}

Vec3 RigidMotion::invert(const Vec3& p) const {
  const double d[3] = {p[0] - translation[0], p[1] - translation[1], p[2] - translation[2]};
  Vec3 q;
  for (int i = 0; i < 3; ++i)
    q[i] = float(rotation[0][i] * d[0] + rotation[1][i] * d[1] + rotation[2][i] * d[2]);
  return q;
}

double lines_agreement(const LineMesh& a, const LineMesh& b, double tau) {
  std::vector<tools::LineSegment> truth;
  for (auto e : b.edges()) {
    const auto h = b.halfedge_handle(e, 0);
    truth.push_back({b.point(b.from_vertex_handle(h)), b.point(b.to_vertex_handle(h))});
  }
  if (truth.empty() && a.n_edges() == 0) return 1.0;
  return tools::score_lines(a, truth, tau).f1;
}

}  // namespace featurelines::bench
