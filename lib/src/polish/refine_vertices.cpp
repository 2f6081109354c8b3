// Step 7 (ours): vertices onto the crease. See refine_vertices.h.
#include "featurelines/refine_vertices.h"

#include "featurelines/errors.h"

#include "internal/geometry.h"
#include "internal/rings.h"

#include <Eigen/Dense>
#include <omp.h>
#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace featurelines {
namespace {

constexpr Index kUnseen = ~Index(0);

// With crease_test_decides, the two-scale angle decides alone where it is clear (at least
// this factor times min_crease_angle_degrees; a weak reading, such as 21 degrees on the
// cylinder's right-angle rim where two wall strips are the best-supported planes, keeps
// the planes' check) and the candidate lies on the crease it measured (its centroid within
// kMaxOffsetSpacings of both fitted planes: a candidate beside a crease measures its angle
// too). Measured: bench/README.md (issue 11).
constexpr double kClearCreaseFactor = 2.0;
constexpr double kMaxOffsetSpacings = 1.5;

// A plane fitted to the points of one large segment near the vertex.
struct PlaneFit {
  Index segment = kUnseen;
  std::size_t count = 0;
  double centroid[3] = {0, 0, 0};
  double normal[3] = {0, 0, 0};  // sum of the points' normals, oriented like the first
};

// Three unit normals closer to coplanar than this (|det|, 1 for orthogonal planes) meet at
// no well-defined corner.
constexpr double kMinCornerDeterminant = 0.3;

// The plane n.y = d of a fit: the mean of its points and its mean normal.
bool plane_of(const PlaneFit& fit, Eigen::Vector3d& n, double& d) {
  n = Eigen::Vector3d(fit.normal[0], fit.normal[1], fit.normal[2]);
  const double length = n.norm();
  if (length == 0 || fit.count == 0) return false;
  n /= length;
  d = n.dot(Eigen::Vector3d(fit.centroid[0], fit.centroid[1], fit.centroid[2]) /
            double(fit.count));
  return true;
}

}  // namespace

void refine_vertices(FeatureGraph& graph, const std::vector<Vec3>& points,
                     const FirstOrderSegmentation& step1, const SegmentGraph& g_all,
                     const RefinementParameters& parameters, std::vector<float>* crease_angles) {
  if (parameters.rings < 1) throw InvalidInput("refine_vertices: rings must be >= 1");
  if (step1.segmentation.segment_of_point.size() != points.size() ||
      step1.one_rings.size() != points.size() || step1.normals.size() != points.size() ||
      step1.segmentation.segment_count() != g_all.vertex_count())
    throw InvalidInput("refine_vertices: the segmentation, its graph and the points disagree");
  const std::vector<Index>& segment_of = step1.segmentation.segment_of_point;
  const std::size_t segment_count = g_all.vertex_count();

  // The points of each segment (counting sort: linear, no per-segment vector).
  std::vector<Index> first(segment_count + 1, 0);
  for (Index s : segment_of) ++first[s + 1];
  for (std::size_t s = 0; s < segment_count; ++s) first[s + 1] += first[s];
  std::vector<Index> members(points.size());
  {
    std::vector<Index> fill(first.begin(), first.end() - 1);
    for (Index p = 0; p < points.size(); ++p) members[fill[segment_of[p]]++] = p;
  }

  // The two-scale crease test: a bend is no crease, however much its normals turn.
  std::vector<float> angles, offsets;
  if (parameters.two_scale_crease_test || crease_angles)
    angles = measure_crease_angles(graph, points, step1, g_all.is_large, parameters.crease_test,
                                   &offsets);

  const auto bend = [&](Index v) {
    return v < angles.size() && !std::isnan(angles[v]) &&
           angles[v] < parameters.min_crease_angle_degrees;
  };

  const double min_sin = std::sin(detail::radians(parameters.min_plane_angle_degrees));
  const double min_crease_cos = std::cos(detail::radians(parameters.min_crease_angle_degrees));
  // Each vertex is decided on its own (it reads the graph and writes only its own
  // position), so the vertices are decided in parallel; the removals and marks wait for
  // all of them and follow the vertex order.
  const std::vector<Index> vertices = graph.vertices();
  constexpr char kShallow = 1;  // removed: no crease there
  // Kept in a gap of a crease: the angle measured there is not its own.
  constexpr char kGap = 2;
  std::vector<char> outcome(vertices.size(), 0);
  struct Scratch {
    std::vector<Index> seen, frontier, next;
    std::vector<PlaneFit> fits;
  };
  std::vector<Scratch> per_thread(std::size_t(std::max(1, omp_get_max_threads())));
#pragma omp parallel for schedule(dynamic, 16) if (vertices.size() > 64)
  for (std::int64_t vi = 0; vi < std::int64_t(vertices.size()); ++vi) {
    const Index v = vertices[std::size_t(vi)];
    if (v >= segment_count || g_all.is_large[v]) continue;
    Scratch& scratch = per_thread[std::size_t(omp_get_thread_num())];
    if (scratch.seen.empty()) scratch.seen.assign(points.size(), kUnseen);
    std::vector<Index>& seen = scratch.seen;
    std::vector<Index>& frontier = scratch.frontier;
    std::vector<Index>& next = scratch.next;
    std::vector<PlaneFit>& fits = scratch.fits;
    if (parameters.two_scale_crease_test && bend(v)) {
      // A bend runs along the line: a gap of one or two failing vertices in a crease (every
      // way out of it reaches, within two edges, a crease that goes on, or a clear crease
      // next to v) is a crease whose outer fit saw a third surface (a corner, a nearby
      // parallel crease), so it stays. Measured (bench/run_quality.sh --peers none):
      // closed loops of the prismatic set 313 -> 331 (chamfered cube 9 -> 16 of 26, fandisk
      // 11 -> 12 of 12), curved mean F1 at 0.2% 0.719 -> 0.739, smooth controls still
      // without lines. Without "goes on" a noisy ellipsoid (0.5%) gets 0.16 diagonals of
      // lines; longer gaps let lines creep along fillet rims.
      const auto passes = [&](Index w) {
        return !std::isnan(angles[w]) && angles[w] >= parameters.min_crease_angle_degrees;
      };
      // A crease goes on beyond w (entered from `from`): w passes and so does a further
      // neighbour. A noisy bend has passing vertices too, but one by one.
      const auto crease_goes_on = [&](Index w, Index from) {
        if (!passes(w)) return false;
        for (Index x : graph.neighbors(w))
          if (x != from && passes(x)) return true;
        return false;
      };
      // A clear crease (twice the threshold) next to v also counts on its own.
      const auto clear = [&](Index w) {
        return !std::isnan(angles[w]) && angles[w] >= 2 * parameters.min_crease_angle_degrees;
      };
      bool in_gap = graph.degree(v) >= 2;
      for (Index w : graph.neighbors(v)) {
        bool reaches = crease_goes_on(w, v) || clear(w);
        for (Index u : graph.neighbors(w))
          reaches = reaches || (u != v && !passes(w) && crease_goes_on(u, w));
        in_gap = in_gap && reaches;
      }
      if (!in_gap) {
        outcome[std::size_t(vi)] |= kShallow;
        continue;
      }
      outcome[std::size_t(vi)] |= kGap;
    }
    // Breadth-first over the 1-rings from the segment's points.
    frontier.assign(members.begin() + first[v], members.begin() + first[v + 1]);
    for (Index p : frontier) seen[p] = v;
    // The scale of a plausible move: the segment's radius, but at least the local sample
    // spacing (most small segments at a crease have one or two points).
    double radius2 = 0, spacing = 0;
    std::size_t ring_entries = 0;
    for (Index p : frontier) {
      radius2 += (points[p] - g_all.representative_point[v]).sqrnorm();
      for (Index q : step1.one_rings[p]) spacing += (points[q] - points[p]).norm();
      ring_entries += step1.one_rings[p].size();
    }
    radius2 /= double(std::max<std::size_t>(1, frontier.size()));
    spacing /= double(std::max<std::size_t>(1, ring_entries));
    radius2 = std::max(radius2, spacing * spacing);
    fits.clear();
    // A junction may be a corner whose third plane lies further out than the first two.
    const int rings = graph.degree(v) >= 3 ? 2 * parameters.rings : parameters.rings;
    detail::walk_rings(
        frontier, next, rings, [&](Index p) { return step1.one_rings[p]; },
        [&](Index q) {
          if (seen[q] == v) return false;
          seen[q] = v;
          return true;
        },
        [&](Index q) {
          const Index s = segment_of[q];
          if (!g_all.is_large[s]) return;
          auto fit = std::find_if(fits.begin(), fits.end(),
                                  [s](const PlaneFit& f) { return f.segment == s; });
          if (fit == fits.end()) {
            fits.emplace_back();
            fit = fits.end() - 1;
            fit->segment = s;
          }
          const Vec3& n = step1.normals[q];
          const double sign = fit->count == 0 || n[0] * fit->normal[0] + n[1] * fit->normal[1] +
                                                         n[2] * fit->normal[2] >= 0
                                  ? 1.0
                                  : -1.0;
          for (int i = 0; i < 3; ++i) {
            fit->centroid[i] += points[q][i];
            fit->normal[i] += sign * n[i];
          }
          ++fit->count;
        });
    if (fits.size() < 2) continue;
    // The best-supported planes first (ties by segment id, for determinism).
    std::sort(fits.begin(), fits.end(), [](const PlaneFit& a, const PlaneFit& b) {
      return a.count != b.count ? a.count > b.count : a.segment < b.segment;
    });
    Eigen::Vector3d n0, n1, n2;
    double d0, d1, d2;
    if (fits[1].count < 3 || !plane_of(fits[0], n0, d0) || !plane_of(fits[1], n1, d1)) continue;
    const double c = n0.dot(n1);
    // The two-scale test alone decides for a clear crease that the candidate lies on.
    const bool decided = parameters.two_scale_crease_test && parameters.crease_test_decides &&
                         v < angles.size() && !std::isnan(angles[v]) &&
                         angles[v] >= kClearCreaseFactor * parameters.min_crease_angle_degrees &&
                         offsets[v] <= kMaxOffsetSpacings;
    if (parameters.min_crease_angle_degrees > 0 && !decided && std::abs(c) > min_crease_cos) {
      outcome[std::size_t(vi)] |= kShallow;
      continue;
    }
    if (1 - c * c < min_sin * min_sin) continue;
    const Vec3& at = graph.position(v);
    const Eigen::Vector3d x(at[0], at[1], at[2]);
    Eigen::Vector3d y;
    // A junction where three independent planes meet is a corner: their common point.
    Eigen::Matrix3d planes;
    bool corner = false;
    if (graph.degree(v) >= 3 && fits.size() >= 3 && fits[2].count >= 3 &&
        plane_of(fits[2], n2, d2)) {
      planes << n0.transpose(), n1.transpose(), n2.transpose();
      if (std::abs(planes.determinant()) >= kMinCornerDeterminant) {
        y = planes.inverse() * Eigen::Vector3d(d0, d1, d2);
        corner = true;
      }
    }
    if (!corner) {
      // Nearest point y to x with n0.y = d0 and n1.y = d1: y = x - a n0 - b n1, where
      // [1 c; c 1] [a b]^T = [n0.x - d0, n1.x - d1]^T.
      const double r0 = n0.dot(x) - d0, r1 = n1.dot(x) - d1, det = 1 - c * c;
      y = x - ((r0 - c * r1) / det) * n0 - ((r1 - c * r0) / det) * n1;
    }
    const double limit = parameters.max_move_factor * parameters.max_move_factor * radius2;
    if ((y - x).squaredNorm() > limit) continue;
    graph.set_position(v, Vec3(float(y[0]), float(y[1]), float(y[2])));
  }
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (outcome[i] & kShallow) graph.remove_vertex(vertices[i]);
  // After the loop, so that every decision saw the measured angles: a gap vertex gets its
  // neighbours' angle (fill_unmeasured_crease_angles) instead of the disturbed measurement.
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (outcome[i] & kGap) angles[vertices[i]] = std::numeric_limits<float>::quiet_NaN();
  if (crease_angles) crease_angles->swap(angles);
}

}  // namespace featurelines
