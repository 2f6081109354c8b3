// Ours (issue 11): the two-scale crease test. See crease_test.h.
#include "featurelines/crease_test.h"

#include "featurelines/errors.h"

#include "internal/geometry.h"
#include "internal/local_pca.h"
#include "internal/spatial_order.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace featurelines {
namespace {

constexpr Index kNone = ~Index(0);
constexpr Index kFar = kNone - 1;  // seen, beyond the outer radius
constexpr double kDegrees = 180.0 / detail::kPi;

// A least-squares plane: sums relative to an origin near the points (no cancellation).
struct PlaneSums {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d products = Eigen::Matrix3d::Zero();
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();  // of the oriented point normals
  int count = 0;
  void add(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    sum += p;
    products += p * p.transpose();
    normal_sum += n;
    ++count;
  }
  void add(const PlaneSums& o) {
    sum += o.sum;
    products += o.products;
    normal_sum += o.normal_sum;
    count += o.count;
  }
  Eigen::Vector3d centroid() const { return sum / count; }
  Eigen::Vector3d normal() const {
    const Eigen::Vector3d c = centroid();
    return detail::principal_axes(products / count - c * c.transpose()).axis[0];
  }
};

// The normal of one side: its least-squares plane's, oriented like the side's mean
// (oriented) point normal. A wide bend's side is no plane: when the two disagree by more
// than kMaxPlaneDeviation the least-squares normal may have flipped onto the side's chord,
// and the mean normal (the bisector of an arc's normals) is taken.
constexpr double kMaxPlaneDeviationCos = 0.866;  // 30 degrees

Eigen::Vector3d side_normal(const PlaneSums& side) {
  Eigen::Vector3d plane = side.normal();
  const Eigen::Vector3d mean = side.normal_sum.normalized();
  if (plane.dot(mean) < 0) plane = -plane;
  return plane.dot(mean) >= kMaxPlaneDeviationCos ? plane : mean;
}

double turn_angle(const PlaneSums& a, const PlaneSums& b) {
  return std::acos(std::clamp(side_normal(a).dot(side_normal(b)), -1.0, 1.0)) * kDegrees;
}

}  // namespace

struct CreaseTest::Gathered {
  Index point;
  double d2;
  Eigen::Vector3d normal;
};

CreaseTest::~CreaseTest() = default;

CreaseTest::CreaseTest(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                       const IndexLists& one_rings, const CreaseTestParameters& parameters)
    : points_(points), normals_(normals), one_rings_(one_rings), parameters_(parameters),
      slot_(points.size(), kNone) {
  if (normals.size() != points.size() || one_rings.size() != points.size())
    throw InvalidInput("crease test: one normal and one 1-ring per point is needed");
  if (!(parameters.scale_spacings >= 1 && parameters.scale_spacings <= 20))
    throw InvalidInput("crease test: scale_spacings must be in [1, 20]");
  if (parameters.min_side_points < 3)
    throw InvalidInput("crease test: min_side_points must be >= 3 (a plane needs three)");
}

CreaseMeasurement CreaseTest::measure(IndexRange seeds) {
  CreaseMeasurement result;
  if (seeds.empty()) return result;
  // The scales are distances from the seeds' centroid: r = rings x the local spacing (the
  // mean 1-ring edge at the seeds), so a bend's turn grows in proportion, r to 2r.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double spacing = 0;
  std::size_t edges = 0;
  for (Index s : seeds) {
    const Vec3& p = points_[s];
    centre += Eigen::Vector3d(p[0], p[1], p[2]);
    for (Index q : one_rings_[s]) spacing += double((points_[q] - p).norm());
    edges += one_rings_[s].size();
  }
  centre /= double(seeds.size());
  spacing /= double(std::max<std::size_t>(1, edges));
  const double inner_radius = parameters_.scale_spacings * spacing, outer_radius = 2 * inner_radius;
  const double inner2 = inner_radius * inner_radius, outer2 = outer_radius * outer_radius;
  const auto distance2 = [&](Index p) {
    return (Eigen::Vector3d(points_[p][0], points_[p][1], points_[p][2]) - centre).squaredNorm();
  };
  std::vector<Gathered>& gathered = gathered_;
  gathered.clear();
  far_.clear();
  const auto normal_of = [&](Index p) {
    return Eigen::Vector3d(normals_[p][0], normals_[p][1], normals_[p][2]);
  };
  // Orients the normal of gathered[i] against its already oriented 1-ring neighbours.
  const auto orient = [&](std::size_t i) {
    Eigen::Vector3d around = Eigen::Vector3d::Zero();
    for (Index q : one_rings_[gathered[i].point]) {
      const Index slot = slot_[q];
      if (slot < i) around += gathered[slot].normal;
    }
    if (i > 0 && around.isZero()) around = gathered[0].normal;
    if (gathered[i].normal.dot(around) < 0) gathered[i].normal = -gathered[i].normal;
  };
  const auto add = [&](Index p, double d2) {
    slot_[p] = Index(gathered.size());
    gathered.push_back({p, d2, normal_of(p)});
    orient(gathered.size() - 1);
  };
  for (Index s : seeds)
    if (slot_[s] == kNone) add(s, distance2(s));
  // Breadth first within the outer radius: a point beyond it is marked (kFar) and neither
  // gathered nor expanded, so the walk costs what the two scales hold. Points reached
  // only through a detour longer than about 2r + 3 rings are left out.
  const int max_rings = int(std::ceil(2 * parameters_.scale_spacings)) + 3;
  std::size_t ring_begin = 0;
  for (int ring = 1; ring <= max_rings; ++ring) {
    const std::size_t ring_end = gathered.size();
    for (std::size_t i = ring_begin; i < ring_end; ++i) {
      if (gathered[i].d2 > outer2) continue;  // a seed beyond the outer radius
      for (Index q : one_rings_[gathered[i].point]) {
        if (slot_[q] != kNone) continue;
        const double d2 = distance2(q);
        if (d2 > outer2) {
          slot_[q] = kFar;
          far_.push_back(q);
        } else {
          add(q, d2);
        }
      }
    }
    ring_begin = ring_end;
  }
  for (Index q : far_) slot_[q] = kNone;
  // Only the points within the outer radius count; ring: 0 inner, 1 outer.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < gathered.size(); ++i) {
    slot_[gathered[i].point] = kNone;
    if (gathered[i].d2 > outer2) continue;
    gathered[kept++] = gathered[i];
  }
  gathered.resize(kept);
  if (gathered.empty()) return result;
  const auto ring_of_gathered = [&](const Gathered& g) { return g.d2 <= inner2 ? 0 : 1; };

  // The sides: split by the direction in which the oriented normals spread most.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Gathered& g : gathered) mean += g.normal;
  if (mean.norm() > 0) mean.normalize();
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  // The spread across the mean normal (a wide bend's normals also fall back along it).
  const auto across = [&](const Eigen::Vector3d& n) { return n - n.dot(mean) * mean; };
  for (const Gathered& g : gathered) {
    const Eigen::Vector3d d = across(g.normal);
    spread += d * d.transpose();
  }
  const detail::PrincipalAxes spread_axes = detail::principal_axes(spread);
  // Normals that all agree (within a degree, as a mean square) are a plane: no crease.
  constexpr double kFlatSpread = 3e-4;  // sin^2(1 degree)
  if (spread_axes.eigenvalue[2] < kFlatSpread * double(gathered.size())) {
    result.measured = gathered.size() >= 2 * std::size_t(parameters_.min_side_points);
    return result;
  }
  const Eigen::Vector3d split = spread_axes.axis[2];
  const Vec3& origin = points_[gathered[0].point];
  PlaneSums inner[2], ring_out[2];
  for (const Gathered& g : gathered) {
    const int side = across(g.normal).dot(split) > 0 ? 1 : 0;
    const Vec3& p = points_[g.point];
    const Eigen::Vector3d x(static_cast<double>(p[0]) - origin[0],
                            static_cast<double>(p[1]) - origin[1],
                            static_cast<double>(p[2]) - origin[2]);
    (ring_of_gathered(g) == 0 ? inner[side] : ring_out[side]).add(x, g.normal);
  }
  if (inner[0].count < parameters_.min_side_points || inner[1].count < parameters_.min_side_points)
    return result;
  PlaneSums all[2] = {inner[0], inner[1]};
  all[0].add(ring_out[0]);
  all[1].add(ring_out[1]);
  result.measured = true;
  result.inner_angle_degrees = turn_angle(inner[0], inner[1]);
  result.outer_angle_degrees = turn_angle(all[0], all[1]);
  result.crease_angle_degrees =
      std::clamp(2 * result.inner_angle_degrees - result.outer_angle_degrees, 0.0, 180.0);
  if (parameters_.cap_at_inner_angle)
    result.crease_angle_degrees = std::min(result.crease_angle_degrees, result.inner_angle_degrees);
  const Eigen::Vector3d at = centre - Eigen::Vector3d(origin[0], origin[1], origin[2]);
  double offset = 0;
  for (const PlaneSums& side : inner)
    offset = std::max(offset, std::abs(side_normal(side).dot(at - side.centroid())));
  result.offset_spacings = spacing > 0 ? offset / spacing : 0;
  return result;
}

std::vector<float> measure_crease_angles(const FeatureGraph& graph, const std::vector<Vec3>& points,
                                         const FirstOrderSegmentation& step1,
                                         const std::vector<char>& segment_is_large,
                                         const CreaseTestParameters& parameters,
                                         std::vector<float>* offsets) {
  const std::vector<Index>& segment_of = step1.segmentation.segment_of_point;
  const std::size_t segment_count = segment_is_large.size();
  if (segment_of.size() != points.size() || step1.segmentation.segment_count() != segment_count)
    throw InvalidInput("measure_crease_angles: the segmentation and its graph disagree");
  std::vector<float> angles(graph.slot_count(), std::numeric_limits<float>::quiet_NaN());
  if (offsets) offsets->assign(graph.slot_count(), std::numeric_limits<float>::quiet_NaN());
  std::vector<Index> candidates;
  for (Index v : graph.vertices())
    if (v < segment_count && !segment_is_large[v]) candidates.push_back(v);
  if (candidates.empty()) return angles;
  // The points of the candidate segments (counting sort over those segments only).
  std::vector<Index> first(segment_count + 1, 0);
  std::vector<char> wanted(segment_count, 0);
  for (Index v : candidates) wanted[v] = 1;
  for (Index s : segment_of)
    if (wanted[s]) ++first[s + 1];
  for (std::size_t s = 0; s < segment_count; ++s) first[s + 1] += first[s];
  std::vector<Index> members(first[segment_count]);
  {
    std::vector<Index> fill(first.begin(), first.end() - 1);
    for (Index p = 0; p < points.size(); ++p)
      if (wanted[segment_of[p]]) members[fill[segment_of[p]]++] = p;
  }
  // Candidates in Morton order of their first point: neighbouring candidates share most of
  // their points, and the points are in the input order (any order), so this keeps them in
  // cache (1M-point fandisk: the test 2x faster). The order changes no measurement.
  {
    std::vector<Vec3> firsts(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i)
      firsts[i] = first[candidates[i]] < first[candidates[i] + 1]
                      ? points[members[first[candidates[i]]]]
                      : Vec3(0, 0, 0);
    const std::vector<Index> order = detail::morton_order(firsts);
    if (order.size() == candidates.size()) {
      std::vector<Index> sorted(candidates.size());
      for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = candidates[order[i]];
      candidates.swap(sorted);
    }
  }
  // Each thread has its own test (its scratch is one index per point); every candidate is
  // measured on its own, so the result does not depend on the threads.
#pragma omp parallel if (candidates.size() > 64)
  {
    CreaseTest test(points, step1.normals, step1.one_rings, parameters);
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t i = 0; i < std::int64_t(candidates.size()); ++i) {
      const Index v = candidates[std::size_t(i)];
      const CreaseMeasurement m =
          test.measure({members.data() + first[v], members.data() + first[v + 1]});
      if (!m.measured) continue;
      angles[v] = float(m.crease_angle_degrees);
      if (offsets) (*offsets)[v] = float(m.offset_spacings);
    }
  }
  return angles;
}

void fill_unmeasured_crease_angles(const FeatureGraph& graph, std::vector<float>& angles) {
  if (angles.size() < graph.slot_count()) angles.resize(graph.slot_count(), std::numeric_limits<float>::quiet_NaN());
  // Rounds outwards from the measured vertices: each round fills the vertices next to a
  // filled one with the mean of their filled neighbours (order-independent within a round).
  std::vector<Index> open;
  for (Index v : graph.vertices())
    if (std::isnan(angles[v])) open.push_back(v);
  std::vector<std::pair<Index, float>> filled;
  while (!open.empty()) {
    filled.clear();
    std::vector<Index> still_open;
    for (Index v : open) {
      double sum = 0;
      int count = 0;
      for (Index w : graph.neighbors(v))
        if (!std::isnan(angles[w])) {
          sum += angles[w];
          ++count;
        }
      if (count > 0) filled.emplace_back(v, float(sum / count));
      else still_open.push_back(v);
    }
    if (filled.empty()) {
      for (Index v : still_open) angles[v] = 0;
      break;
    }
    for (const auto& [v, a] : filled) angles[v] = a;
    open.swap(still_open);
  }
}

}  // namespace featurelines
