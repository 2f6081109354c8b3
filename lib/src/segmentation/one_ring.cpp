// The 1-ring of every point (section 2.2): its neighbours in the 2D Delaunay triangulation
// of its k nearest neighbours projected on their least-squares plane.
//
// How: p's Delaunay neighbours are exactly the points whose perpendicular bisector with p
// contributes an edge of p's Voronoi cell. The cell is the intersection of the half-planes
// "closer to p than to q"; we compute it by clipping a large square by each half-plane in
// turn (convex polygon clipping, O(k^2) per point), each edge remembering which neighbour
// made it. No global triangulation is needed and every point is independent.
#include "featurelines/errors.h"
#include "featurelines/segmentation.h"

#include "internal/block_gather.h"
#include "internal/geometry.h"
#include "internal/index_checks.h"
#include "internal/large_buffers.h"
#include "internal/local_pca.h"
#include "internal/parallel.h"
#include "segmentation/ranked.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace featurelines {
namespace {

/// A projected neighbour whose distance to p in the plane is below this fraction of the
/// farthest one coincides with p (a duplicate, or a point straight above p): it carries
/// no direction and is skipped.
constexpr double kCoincidentFraction = 1e-6;
/// Voronoi edges shorter than this fraction of the nearest projected distance are dropped.
/// They arise where four or more points are (nearly) co-circular, as on a regular grid:
/// dropping them makes the choice between the two possible diagonals deterministic (and
/// neither is taken), instead of left to rounding noise. Grid coordinates stored as float
/// are co-circular only up to ~1e-7 of their magnitude, hence the generous margin.
constexpr double kShortEdgeFraction = 1e-4;
/// Half-size of the initial square, relative to the farthest projected neighbour. Where p
/// is on the hull of its neighbourhood its cell is unbounded; the square closes it. A hull
/// edge whose Voronoi ray starts beyond this (a nearly flat triangle) is not found.
constexpr double kSquareFraction = 1e3;
/// A cell vertex closer than this fraction of the farthest projected neighbour to a
/// bisector is on it. Far above the rounding of the clipping (~1e-13 of it, the square
/// being 1e3 times larger), far below any real geometric difference.
constexpr double kOnLineFraction = 1e-9;

/// The data border (data_borders.h): the centroid of the projected neighbours lies off the
/// point, away from their widest angular gap, by more than this fraction of their mean
/// distance (about 0.42 on the straight edge of a uniformly sampled region, near 0 inside
/// it, and across a scan line, whose neighbours lie along it) ...
constexpr double kBorderCentroidFraction = 0.25;
/// ... and they leave an angular gap wider than this (radians, 110 degrees: inside a
/// uniformly sampled region of 15 neighbours the widest gap is about 80 degrees).
constexpr double kBorderGap = detail::radians(110.0);

struct CellVertex {
  double x, y;
  int edge_label;  ///< neighbour slot that made the edge from this vertex to the next; -1: square
};

/// Scratch buffers of one thread, sized for k once.
struct Scratch {
  std::vector<double> u, v, half_r2;
  std::vector<char> usable;
  std::vector<CellVertex> cell, clipped;
  std::vector<double> f;  ///< the clip line's function at each cell vertex
  std::vector<Index> ring;
  /// Whether the last point is on the border of its projected neighbourhood (the border of
  /// the sampled region, data_borders.h).
  bool on_hull = false;
  std::vector<double> angle;

  explicit Scratch(std::size_t k)
      // A convex cell gains at most one vertex per clip: 4 + k; the rest is a margin.
      : u(k), v(k), half_r2(k), usable(k), cell(2 * k + 8), clipped(2 * k + 8), f(2 * k + 8) {
    ring.reserve(k);
    angle.reserve(k);
  }
};

/// Clips the convex cell (n vertices in `in`, f[j] = x_j*wx + y_j*wy - c computed by the
/// caller, once per vertex) by the half-plane x*wx + y*wy <= c, writing the result to
/// `out` (room for `capacity` vertices); the new edge along the clip line is labelled
/// `label`. A vertex within `tolerance` (in units of f = x.w - c) of the line
/// counts as inside: rounding then cannot make a convex cell look as if the line crossed
/// it more than twice, and a vertex on the line (co-circular points) is not cut off.
std::size_t clip(const CellVertex* in, const double* f, std::size_t n, double tolerance,
                 int label, CellVertex* out, std::size_t capacity) {
  std::size_t m = 0;
  for (std::size_t j = 0; j < n && m + 2 <= capacity; ++j) {
    const std::size_t next = j + 1 == n ? 0 : j + 1;
    const CellVertex& a = in[j];
    const CellVertex& b = in[next];
    const double fa = f[j];
    const double fb = f[next];
    const bool a_in = fa <= tolerance, b_in = fb <= tolerance;
    if (a_in) out[m++] = a;
    if (a_in != b_in) {
      // Clamped: with the tolerance the exact crossing may lie just beyond a or b.
      const double t = std::min(1.0, std::max(0.0, fa / (fa - fb)));
      const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
      // Leaving: the clip line follows. Entering: the rest of a->b follows.
      out[m++] = {x, y, a_in ? label : a.edge_label};
    }
  }
  return m;
}

/// The 1-ring of point i from its k nearest neighbours, into scratch.ring (sorted).
void one_ring_of(const std::vector<Vec3>& points, Index i, IndexRange neighbors,
                 const Index* rank, Scratch& s) {
  // Sorted by rank (by index when there is none).
  const auto by_rank = [rank](Index a, Index b) { return rank ? rank[a] < rank[b] : a < b; };
  const Vec3& p = points[i];
  const std::size_t k = neighbors.size();
  s.ring.clear();
  s.on_hull = false;

  detail::CovarianceAccumulator acc(p);
  acc.add(p);
  for (Index q : neighbors) acc.add(points[q]);
  const detail::PrincipalAxes axes = detail::principal_axes(acc.covariance());
  // The plane is spanned by the two largest axes. On a collinear neighbourhood it still
  // contains the line, so the clipping below gives the nearest point on either side, the
  // Delaunay "triangulation" of collinear points.
  const Eigen::Vector3d& e_u = axes.axis[2];
  const Eigen::Vector3d& e_v = axes.axis[1];

  double r2_max = 0;
  for (std::size_t j = 0; j < k; ++j) {
    const Vec3& q = points[neighbors[j]];
    const double dx = double(q[0]) - double(p[0]);
    const double dy = double(q[1]) - double(p[1]);
    const double dz = double(q[2]) - double(p[2]);
    s.u[j] = dx * e_u[0] + dy * e_u[1] + dz * e_u[2];
    s.v[j] = dx * e_v[0] + dy * e_v[1] + dz * e_v[2];
    s.half_r2[j] = 0.5 * (s.u[j] * s.u[j] + s.v[j] * s.v[j]);
    r2_max = std::max(r2_max, 2 * s.half_r2[j]);
  }
  const double coincident2 = kCoincidentFraction * kCoincidentFraction * r2_max;
  double r2_near = r2_max;
  bool any_usable = false;
  for (std::size_t j = 0; j < k; ++j) {
    s.usable[j] = r2_max > 0 && 2 * s.half_r2[j] > coincident2;
    if (s.usable[j]) {
      any_usable = true;
      r2_near = std::min(r2_near, 2 * s.half_r2[j]);
    }
  }
  if (!any_usable) {
    // All k neighbours coincide with p (or project onto it): no triangulation. They are its only
    // link to the cloud, so they are its 1-ring.
    s.ring.assign(neighbors.begin(), neighbors.end());
    std::sort(s.ring.begin(), s.ring.end(), by_rank);
    return;
  }

  const double r_max = std::sqrt(r2_max);
  const double half = kSquareFraction * r_max;
  CellVertex* cell = s.cell.data();
  CellVertex* clipped = s.clipped.data();
  cell[0] = {-half, -half, -1};
  cell[1] = {half, -half, -1};
  cell[2] = {half, half, -1};
  cell[3] = {-half, half, -1};
  std::size_t n = 4;
  double cell_r2 = 2 * half * half;  // squared distance of the farthest cell vertex
  // Nearest first: the near bisectors shrink the cell early, so most far ones are
  // rejected by the radius test without clipping.
  for (std::size_t j = 0; j < k; ++j) {
    if (!s.usable[j]) continue;
    // The bisector of q lies at distance |w|/2 from p; it cannot cut a cell whose
    // vertices are all within that distance.
    if (0.5 * s.half_r2[j] >= cell_r2) continue;
    const double tolerance = kOnLineFraction * r_max * std::sqrt(2 * s.half_r2[j]);
    const double wx = s.u[j], wy = s.v[j], c = s.half_r2[j];
    bool cuts = false;
    for (std::size_t m = 0; m < n; ++m) {
      s.f[m] = cell[m].x * wx + cell[m].y * wy - c;
      cuts |= s.f[m] > tolerance;
    }
    // No vertex beyond the line: the clip would return the cell unchanged.
    if (!cuts) continue;
    n = clip(cell, s.f.data(), n, tolerance, int(j), clipped, s.clipped.size());
    std::swap(cell, clipped);
    cell_r2 = 0;
    for (std::size_t m = 0; m < n; ++m)
      cell_r2 = std::max(cell_r2, cell[m].x * cell[m].x + cell[m].y * cell[m].y);
  }

  // On the hull: the cell reaches beyond twice the farthest neighbour (a gap of about a
  // half-turn). That alone also holds beside scan lines; see kBorderCentroidFraction.
  s.on_hull = false;
  if (cell_r2 > 4 * r2_max) {
    double cu = 0, cv = 0, r_sum = 0;
    std::size_t m = 0;
    for (std::size_t j = 0; j < k; ++j)
      if (s.usable[j]) {
        cu += s.u[j];
        cv += s.v[j];
        r_sum += std::sqrt(2 * s.half_r2[j]);
        ++m;
      }
    // The cheap test first: the angles only where the centroid is off.
    if (m >= 3 && std::sqrt(cu * cu + cv * cv) > kBorderCentroidFraction * r_sum) {
      s.angle.clear();
      for (std::size_t j = 0; j < k; ++j)
        if (s.usable[j]) s.angle.push_back(std::atan2(s.v[j], s.u[j]));
      std::sort(s.angle.begin(), s.angle.end());
      constexpr double kTwoPi = 2 * detail::kPi;
      double gap = s.angle.front() + kTwoPi - s.angle.back(), gap_from = s.angle.back();
      for (std::size_t j = 1; j < s.angle.size(); ++j)
        if (s.angle[j] - s.angle[j - 1] > gap) {
          gap = s.angle[j] - s.angle[j - 1];
          gap_from = s.angle[j - 1];
        }
      // The centroid must lie off on the far side of the gap: along a scan line the
      // neighbours leave a half-turn empty beside it, and their centroid is off along it.
      const double middle = gap_from + gap / 2;
      const double inward = -(cu * std::cos(middle) + cv * std::sin(middle));
      s.on_hull = gap > kBorderGap && inward > kBorderCentroidFraction * r_sum;
    }
  }
  const double short2 = kShortEdgeFraction * kShortEdgeFraction * r2_near;
  for (std::size_t m = 0; m < n; ++m) {
    const CellVertex& a = cell[m];
    if (a.edge_label < 0) continue;
    const CellVertex& b = cell[m + 1 == n ? 0 : m + 1];
    const double ex = b.x - a.x, ey = b.y - a.y;
    if (ex * ex + ey * ey <= short2) continue;
    s.ring.push_back(neighbors[std::size_t(a.edge_label)]);
  }
  std::sort(s.ring.begin(), s.ring.end(), by_rank);
  s.ring.erase(std::unique(s.ring.begin(), s.ring.end()), s.ring.end());
}

}  // namespace

IndexLists one_ring_neighborhoods(const std::vector<Vec3>& points,
                                  const IndexLists& k_neighbors) {
  return detail::one_ring_neighborhoods_ranked(points, k_neighbors, nullptr);
}

IndexLists detail::one_ring_neighborhoods_ranked(const std::vector<Vec3>& points,
                                                 const IndexLists& k_neighbors,
                                                 const Index* rank, std::vector<char>* on_hull) {
  const std::size_t n = points.size();
  if (k_neighbors.size() != n)
    throw InvalidInput("the neighbour lists are for " + std::to_string(k_neighbors.size()) +
                       " points but the point cloud has " + std::to_string(n));
  std::size_t k_max = 0;
  for (std::size_t i = 0; i < n; ++i) k_max = std::max(k_max, k_neighbors[i].size());
  if (!detail::all_below(k_neighbors.items, n))
    for (Index q : k_neighbors.items)
      if (q >= n)
        throw InvalidInput("a neighbour list refers to point " + std::to_string(q) +
                           " of a cloud of " + std::to_string(n) + " points");

  // Each block of points appends its lists to its own buffer (internal/block_gather.h); the
  // buffers are then copied out in block order: the same result for any thread count and
  // schedule, and no n x k scratch array is needed.
  std::vector<Index> counts = detail::large_vector<Index>(n);
  if (on_hull) on_hull->assign(n, 0);
  std::vector<std::vector<Index>> block_items = detail::gather_per_block<Index>(
      n, [k_max] { return Scratch(k_max); },
      [&](std::size_t first, std::size_t last, std::vector<Index>& items, Scratch& scratch) {
        items.reserve((last - first) * 7);  // a planar Delaunay vertex has 6 neighbours on average
        for (std::size_t i = first; i < last; ++i) {
          one_ring_of(points, Index(i), k_neighbors[i], rank, scratch);
          items.insert(items.end(), scratch.ring.begin(), scratch.ring.end());
          counts[i] = Index(scratch.ring.size());
          if (on_hull) (*on_hull)[i] = scratch.on_hull ? 1 : 0;
        }
      });

  IndexLists rings;
  detail::reserve_large(rings.offsets, n + 1);
  rings.offsets.resize(n + 1);
  rings.offsets[0] = 0;
  for (std::size_t i = 0; i < n; ++i) rings.offsets[i + 1] = rings.offsets[i] + counts[i];
  detail::reserve_large(rings.items, rings.offsets[n]);
  rings.items.resize(rings.offsets[n]);
#pragma omp parallel for schedule(static) if (n > std::size_t(detail::parallel_minimum()))
  for (std::int64_t b = 0; b < std::int64_t(block_items.size()); ++b) {
    std::vector<Index>& items = block_items[std::size_t(b)];
    std::copy(items.begin(), items.end(),
              rings.items.begin() + rings.offsets[std::size_t(b) * detail::kPointBlock]);
    std::vector<Index>().swap(items);  // release each block as soon as it is copied
  }
  return rings;
}

}  // namespace featurelines
