// Neighbourhoods across scan lines (issue 12, see neighbors_across_scan_lines).
//
// Where a scanner's lines are farther apart than the extent of k nearest neighbours along
// one line (a surface seen at a grazing angle to the scan direction), those neighbours are
// one line: their plane is undetermined about the line, so the normal follows the noise
// and the 1-ring (triangulated in that plane) links the point along its line only. Such a
// point keeps its nearest half and takes the other half from the nearest points off its
// line, as many on each side of it as there are: the neighbourhood spans the surface.
#include "featurelines/errors.h"
#include "featurelines/segmentation.h"

#include "internal/geometry.h"
#include "internal/index_checks.h"
#include "internal/knn_tree.h"
#include "internal/large_buffers.h"
#include "internal/local_pca.h"
#include "internal/parallel.h"
#include "segmentation/ranked.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace featurelines {
namespace {

/// A neighbourhood whose spread ratio (sqrt of the middle over the largest eigenvalue) is
/// below this lies along one line. An even sample's are 0.6-0.9 (a straight data border's
/// half disc about 0.5), one scan line's (with its width and noise) 0.05-0.15; between
/// them lie neighbourhoods that already reach a second line at their ends.
constexpr double kLineSpread = 0.15;
/// A point is off the line when its distance from it exceeds this many RMS widths of the
/// line's own points (the width of a scan line and its noise, 3 sigma) ...
constexpr double kOffLineWidths = 3.0;
/// The candidates for the points off the line: this many times the list's length nearest
/// points, then (for the lists that found none off the line) 4 times as many again.
constexpr std::size_t kFirstCandidates = 4;
constexpr std::size_t kSecondCandidates = 16;
/// The plane across the line is voted for by this many times the list's length nearest
/// points off the line, each within kPlaneTolerance of the plane counting for it.
constexpr std::size_t kPlaneVotes = 2;
constexpr double kPlaneTolerance = detail::radians(15.0);

struct Scratch {
  std::vector<Index> off, side_a, side_b, chosen;
  std::vector<double> angle;
};

struct LineAxes {
  bool on_line = false;
  Eigen::Vector3d centroid, direction;
  double off_line = 0;  ///< distance from the line beyond which a point is off it
};

/// Whether the neighbours lie along one line: the spread ratio alone (no eigenvectors, no
/// distances; every point takes this test).
bool along_one_line(const std::vector<Vec3>& points, Index i, IndexRange neighbors) {
  if (neighbors.size() < 3) return false;
  detail::CovarianceAccumulator acc(points[i]);
  acc.add(points[i]);
  for (Index q : neighbors) acc.add(points[q]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(acc.covariance(), Eigen::EigenvaluesOnly);
  const double spread = detail::spread_ratio(eigen.eigenvalues()[1], eigen.eigenvalues()[2]);
  return spread >= 0 && spread < kLineSpread;
}

LineAxes line_of(const std::vector<Vec3>& points, Index i, IndexRange neighbors) {
  LineAxes line;
  if (neighbors.size() < 3) return line;
  const Vec3& p = points[i];
  detail::CovarianceAccumulator acc(p);
  acc.add(p);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double nearest = -1;
  for (Index q : neighbors) {
    acc.add(points[q]);
    for (int d = 0; d < 3; ++d) sum[d] += double(points[q][d]) - double(p[d]);
    const double distance = double((points[q] - p).norm());
    if (distance > 0 && (nearest < 0 || distance < nearest)) nearest = distance;
  }
  const detail::PrincipalAxes axes = detail::principal_axes(acc.covariance());
  const double spread = detail::spread_ratio(axes.eigenvalue[1], axes.eigenvalue[2]);
  if (spread < 0 || nearest < 0 || !(spread < kLineSpread)) return line;
  line.on_line = true;
  line.centroid = sum / double(neighbors.size() + 1);
  line.direction = axes.axis[2];
  // At least the nearest neighbour's distance: the points of an exact line (no width)
  // still need a step to be off it.
  line.off_line = std::max(kOffLineWidths * std::sqrt(std::max(0.0, axes.eigenvalue[0] +
                                                                         axes.eigenvalue[1])),
                           nearest);
  return line;
}

/// Rewrites `list` (nearest first) from the candidates (nearest first): its nearest
/// len - a stay, a = min(len / 2, found) are the nearest off the line in the plane through
/// it that most of the nearest points off it support (near a crease the other face's points
/// are off the line too, but in another plane), at most half of them on either side of it
/// while the other side has more. Returns whether any candidate was off the line.
bool rebalance(const std::vector<Vec3>& points, Index i, const LineAxes& line, Index* list,
               std::size_t len, const Index* candidates, std::size_t candidate_count,
               const std::vector<char>* excluded, Scratch& s) {
  const std::size_t wanted = len / 2;
  // Two directions across the line.
  const Eigen::Vector3d& d = line.direction;
  const Eigen::Vector3d e1 = (std::abs(d[0]) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
                                 .cross(d)
                                 .normalized();
  const Eigen::Vector3d e2 = d.cross(e1);
  const Vec3& p = points[i];
  s.off.clear();
  s.angle.clear();
  for (std::size_t c = 0; c < candidate_count && s.off.size() < kPlaneVotes * len; ++c) {
    const Index q = candidates[c];
    if (excluded && (*excluded)[q]) continue;
    Eigen::Vector3d w;
    for (int k = 0; k < 3; ++k) w[k] = double(points[q][k]) - double(p[k]) - line.centroid[k];
    const Eigen::Vector3d perpendicular = w - w.dot(d) * d;
    if (!(perpendicular.norm() > line.off_line)) continue;
    s.off.push_back(q);
    s.angle.push_back(std::atan2(perpendicular.dot(e2), perpendicular.dot(e1)));
  }
  if (s.off.empty()) return false;
  // The plane through the line with most of them within kPlaneTolerance of it: the angle
  // of each point about the line, modulo a half-turn (both sides of the line lie in it).
  const auto half_turn_distance = [](double a, double b) {
    double x = std::fmod(std::abs(a - b), detail::kPi);
    return std::min(x, detail::kPi - x);
  };
  std::size_t best = 0, best_votes = 0;
  for (std::size_t a = 0; a < s.off.size(); ++a) {
    std::size_t votes = 0;
    for (std::size_t b = 0; b < s.off.size(); ++b)
      votes += half_turn_distance(s.angle[a], s.angle[b]) <= kPlaneTolerance ? 1 : 0;
    if (votes > best_votes) {
      best_votes = votes;
      best = a;
    }
  }
  const double plane_angle = s.angle[best];
  s.side_a.clear();
  s.side_b.clear();
  for (std::size_t c = 0; c < s.off.size(); ++c) {
    if (half_turn_distance(s.angle[c], plane_angle) > kPlaneTolerance) continue;
    const double along = std::cos(s.angle[c] - plane_angle);
    (along >= 0 ? s.side_a : s.side_b).push_back(s.off[c]);
  }
  // Half of the wanted points from each side; the rest from whichever side has more.
  std::size_t from_a = std::min(s.side_a.size(), (wanted + 1) / 2);
  const std::size_t from_b = std::min(s.side_b.size(), wanted - from_a);
  from_a = std::min(s.side_a.size(), wanted - from_b);
  const std::size_t keep = len - from_a - from_b;
  // The kept nearest may hold some of the chosen (a short list): no duplicates, the
  // list refilled from its farther entries.
  std::vector<Index>& chosen = s.chosen;
  chosen.assign(list, list + keep);
  const auto taken = [&chosen](Index q) {
    return std::find(chosen.begin(), chosen.end(), q) != chosen.end();
  };
  for (std::size_t j = 0; j < from_a; ++j)
    if (!taken(s.side_a[j])) chosen.push_back(s.side_a[j]);
  for (std::size_t j = 0; j < from_b; ++j)
    if (!taken(s.side_b[j])) chosen.push_back(s.side_b[j]);
  for (std::size_t j = keep; j < len && chosen.size() < len; ++j)
    if (!taken(list[j])) chosen.push_back(list[j]);
  std::copy(chosen.begin(), chosen.end(), list);
  return true;
}

}  // namespace

IndexLists neighbors_across_scan_lines(const std::vector<Vec3>& points,
                                       const IndexLists& k_neighbors,
                                       const std::vector<char>* excluded) {
  IndexLists result = k_neighbors;
  detail::complete_across_scan_lines(points, result, nullptr, excluded);
  return result;
}

std::size_t detail::complete_across_scan_lines(const std::vector<Vec3>& points,
                                               IndexLists& k_neighbors, const Index* rank,
                                               const std::vector<char>* excluded) {
  const std::size_t n = points.size();
  if (k_neighbors.size() != n)
    throw InvalidInput("neighbors_across_scan_lines: one neighbour list per point is needed");
  if (excluded && excluded->size() != n)
    throw InvalidInput("neighbors_across_scan_lines: one exclusion flag per point is needed");
  if (!detail::all_below(k_neighbors.items, n))
    for (Index q : k_neighbors.items)
      if (q >= n)
        throw InvalidInput("a neighbour list refers to point " + std::to_string(q) +
                           " of a cloud of " + std::to_string(n) + " points");
  IndexLists& result = k_neighbors;  // rewritten in place; a list is read before it is
                                     // rewritten, and only once
  std::size_t changed = 0;

  // The points whose neighbours lie along a line, in index order.
  std::vector<char> on_line = detail::large_vector<char>(n, 0);
  std::size_t longest = 0;
  const std::int64_t count = std::int64_t(n);
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t i = 0; i < count; ++i) {
    if (excluded && (*excluded)[std::size_t(i)]) continue;
    on_line[std::size_t(i)] =
        along_one_line(points, Index(i), k_neighbors[std::size_t(i)]) ? 1 : 0;
  }
  std::vector<Index> queries;
  for (std::size_t i = 0; i < n; ++i)
    if (on_line[i]) {
      queries.push_back(Index(i));
      longest = std::max(longest, k_neighbors[i].size());
    }
  if (queries.empty()) return 0;

  for (std::size_t factor : {kFirstCandidates, kSecondCandidates}) {
    const std::size_t kk = std::min(n - 1, factor * longest);
    std::vector<Index> candidates(queries.size() * kk);
    detail::tree_neighbors(points, kk, &queries, rank, candidates.data(), true);
    std::vector<char> found(queries.size(), 0);
    const std::int64_t query_count = std::int64_t(queries.size());
#pragma omp parallel if (query_count > detail::parallel_minimum() / 16)
    {
      Scratch scratch;
#pragma omp for schedule(static)
      for (std::int64_t s = 0; s < query_count; ++s) {
        const Index i = queries[std::size_t(s)];
        const LineAxes line = line_of(points, i, k_neighbors[i]);
        Index* list = result.items.data() + result.offsets[i];
        const std::size_t len = result.offsets[i + 1] - result.offsets[i];
        found[std::size_t(s)] = rebalance(points, i, line, list, len,
                                          candidates.data() + std::size_t(s) * kk, kk,
                                          excluded, scratch)
                                    ? 1
                                    : 0;
      }
    }
    std::vector<Index> remaining;
    for (std::size_t s = 0; s < queries.size(); ++s) {
      if (found[s]) ++changed;
      if (!found[s]) remaining.push_back(queries[s]);
    }
    queries.swap(remaining);
    if (queries.empty() || kk == n - 1) break;
  }
  return changed;
}

}  // namespace featurelines
