// Step 7, item 4 (ours): joining line ends by their direction. See close_gaps.h.
#include "featurelines/close_gaps.h"

#include "featurelines/errors.h"

#include "internal/geometry.h"
#include "internal/rings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace featurelines {
namespace {

constexpr Index kNone = ~Index(0);
// Phase 2 joins an end only to a line that makes at least this angle with its direction.
constexpr double kMinCrossingAngle = detail::radians(30.0);

struct Candidate {
  double cost;
  Index p, q;        // p: an end; q: the partner end or the target vertex
  bool corner;       // join through a new vertex at `meeting`
  Vec3 meeting;
  bool operator<(const Candidate& o) const {
    return std::tie(cost, p, q) < std::tie(o.cost, o.p, o.q);
  }
};

// Here a zero vector (coincident points) counts as pointing away: angle pi, so it never
// passes the direction test of a join and always "crosses".
double angle_between(const Vec3& u, const Vec3& v) {
  const double angle = detail::angle_between(u, v);
  return angle == detail::kNoAngle ? detail::kPi : angle;
}

// The direction in which the line leaves its end `p`: from the vertex up to `edges` steps
// back along the chain towards `p`. Several edges, because single segment steps zigzag.
Vec3 end_direction(const FeatureGraph& g, const std::vector<Vec3>& pos, Index p, int edges) {
  Index previous = p, current = g.neighbors(p)[0];
  for (int i = 1; i < edges && g.degree(current) == 2; ++i) {
    const auto& nb = g.neighbors(current);
    const Index next = nb[0] == previous ? nb[1] : nb[0];
    previous = current;
    current = next;
  }
  Vec3 d = pos[p] - pos[current];
  const float n = d.norm();
  return n > 0 ? d / n : Vec3(0, 0, 0);
}

// Vertices at most `hops` edges from `p` (their own line near the end): never partners,
// or a line would be closed onto itself into a tiny loop.
void mark_near(const FeatureGraph& g, Index p, int hops, std::vector<Index>& mark,
               Index stamp, std::vector<Index>& frontier) {
  frontier.assign(1, p);
  mark[p] = stamp;
  std::vector<Index> next;
  detail::walk_rings(
      frontier, next, hops, [&g](Index v) -> const std::vector<Index>& { return g.neighbors(v); },
      [&](Index u) {
        if (mark[u] == stamp) return false;
        mark[u] = stamp;
        return true;
      },
      [](Index) {});
}

}  // namespace

double median_edge_length(const FeatureGraph& graph) {
  const std::vector<Vec3>& positions = graph.positions();
  std::vector<double> lengths;
  for (const Edge& e : graph.edges())
    lengths.push_back((positions[e.first] - positions[e.second]).norm());
  if (lengths.empty()) return 0.0;
  auto mid = lengths.begin() + lengths.size() / 2;
  std::nth_element(lengths.begin(), mid, lengths.end());
  return *mid;
}

FeatureGraph close_gaps(FeatureGraph graph, const GapClosingParameters& parameters) {
  if (!(parameters.max_gap >= 0) || !std::isfinite(parameters.max_gap))
    throw InvalidInput("close_gaps: max_gap must be finite and >= 0");
  if (parameters.direction_edges < 1)
    throw InvalidInput("close_gaps: direction_edges must be >= 1");
  if (parameters.max_gap == 0) return graph;
  const double max_gap = parameters.max_gap;
  const double max_angle = detail::radians(parameters.max_angle_degrees);
  const int exclusion_hops = 2 * parameters.direction_edges + 2;
  // The graph's own vector: indexing it stays valid when a corner slot is appended.
  const std::vector<Vec3>& positions = graph.positions();

  std::vector<Index> ends;
  for (Index v : graph.vertices())
    if (graph.degree(v) == 1) ends.push_back(v);
  std::vector<Vec3> direction(graph.slot_count(), Vec3(0, 0, 0));
  for (Index p : ends)
    direction[p] = end_direction(graph, positions, p, parameters.direction_edges);

  std::vector<Index> mark(graph.slot_count(), kNone), frontier;

  // Phase 1: pairs of ends, facing each other (direct) or with meeting rays (corner).
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const Index p = ends[i];
    mark_near(graph, p, exclusion_hops, mark, p, frontier);
    const Vec3 &dp = direction[p], &xp = positions[p];
    for (std::size_t j = i + 1; j < ends.size(); ++j) {
      const Index q = ends[j];
      if (mark[q] == p) continue;
      const Vec3 &dq = direction[q], &xq = positions[q];
      const double gap = (xq - xp).norm();
      if (gap > 2 * max_gap) continue;
      if (gap <= max_gap && angle_between(dp, xq - xp) <= max_angle &&
          angle_between(dq, xp - xq) <= max_angle) {
        candidates.push_back({gap, p, q, false, Vec3(0, 0, 0)});
        continue;
      }
      // Closest points of the rays xp + s dp and xq + t dq.
      const Vec3 w = xp - xq;
      const double b = dp | dq, d = dp | w, e = dq | w, denom = 1 - b * b;
      if (denom < 0.25) continue;  // nearly parallel rays (within 30 degrees) never meet
      const double s = (b * e - d) / denom, t = (e - b * d) / denom;
      if (s <= 0 || t <= 0 || s > max_gap || t > max_gap) continue;
      const Vec3 on_p = xp + dp * float(s), on_q = xq + dq * float(t);
      if ((on_p - on_q).norm() > 0.3 * std::max(s, t)) continue;
      candidates.push_back({s + t, p, q, true, (on_p + on_q) * 0.5f});
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const Candidate& c : candidates) {
    if (graph.degree(c.p) != 1 || graph.degree(c.q) != 1) continue;
    if (c.corner) {
      const Index corner = graph.add_slot(c.meeting);
      graph.add_edge(c.p, corner);
      graph.add_edge(corner, c.q);
    } else {
      graph.add_edge(c.p, c.q);
    }
  }

  // Phase 2: an end whose ray hits another line joins its nearest vertex there.
  mark.assign(graph.slot_count(), kNone);
  std::vector<Index> line_vertices;
  for (Index v : graph.vertices())
    if (graph.degree(v) > 0) line_vertices.push_back(v);
  // Sorted by x, so each end scans only the slab |x - x_p| <= max_gap.
  std::sort(line_vertices.begin(), line_vertices.end(), [&](Index a, Index b) {
    return std::make_pair(positions[a][0], a) < std::make_pair(positions[b][0], b);
  });
  candidates.clear();
  for (Index p : ends) {
    if (graph.degree(p) != 1) continue;
    mark_near(graph, p, exclusion_hops, mark, p, frontier);
    const Vec3 &dp = direction[p], &xp = positions[p];
    auto first = std::lower_bound(line_vertices.begin(), line_vertices.end(), xp[0] - max_gap,
                                  [&](Index v, double x) { return positions[v][0] < x; });
    for (auto it = first; it != line_vertices.end() && positions[*it][0] <= xp[0] + max_gap;
         ++it) {
      const Index w = *it;
      if (mark[w] == p) continue;
      const double gap = (positions[w] - xp).norm();
      if (gap > max_gap || angle_between(dp, positions[w] - xp) > max_angle) continue;
      // The other line must cross the ray, not run beside it: a line parallel to the end's
      // direction is not where the end's crease meets another.
      bool crosses = false;
      for (Index u : graph.neighbors(w))
        crosses |= angle_between(dp, positions[u] - positions[w]) >= kMinCrossingAngle &&
                   angle_between(-dp, positions[u] - positions[w]) >= kMinCrossingAngle;
      if (!crosses) continue;
      candidates.push_back({gap, p, w, false, Vec3(0, 0, 0)});
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const Candidate& c : candidates)
    if (graph.degree(c.p) == 1) graph.add_edge(c.p, c.q);
  return graph;
}

}  // namespace featurelines
