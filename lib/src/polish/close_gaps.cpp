// Step 7, item 4 (ours): joining line ends by their direction. See close_gaps.h.
#include "featurelines/close_gaps.h"

#include "featurelines/errors.h"

#include "graph_walks.h"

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
    const Index next = detail::next_along_chain(g, previous, current);
    previous = current;
    current = next;
  }
  Vec3 d = pos[p] - pos[current];
  const float n = d.norm();
  return n > 0 ? d / n : Vec3(0, 0, 0);
}

// Distance from x to the segment [a, b].
double distance_to_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.sqrnorm();
  const double t = length2 > 0 ? std::clamp(double((x - a) | ab) / length2, 0.0, 1.0) : 0.0;
  return (x - (a + ab * float(t))).norm();
}

// Between the phases: the vertices at a line's end that lie along another line (within
// `radius` of one of its edges, running within 45 degrees of it) are cut back to where the
// line leaves it. Such a tail is the crease of the other line, taken by this one's last
// vertices near a corner; it points along the other line, so no join by direction would
// take it, and the end it leaves, where this line's own crease stops, is the one to join.
// The other line's edges near an end of its own (within the tail length) do not count:
// two ends side by side are for the joins by direction. A run longer than the tail length
// is a doubled line and stays; a short line lying wholly along another is cut from both
// its ends, so it goes.
std::size_t cut_doubled_tails(FeatureGraph& graph, double radius, int max_tail,
                              int exclusion_hops) {
  if (!(radius > 0)) return 0;
  const std::vector<Vec3>& positions = graph.positions();
  std::vector<Index> ends;
  for (Index v : graph.vertices())
    if (graph.degree(v) == 1) ends.push_back(v);
  if (ends.empty()) return 0;
  // Within max_tail edges of an end (breadth first from all ends at once).
  std::vector<char> near_end(graph.slot_count(), 0);
  {
    std::vector<Index> frontier = ends, next;
    for (Index p : ends) near_end[p] = 1;
    detail::walk_rings(
        frontier, next, max_tail,
        [&graph](Index v) -> const std::vector<Index>& { return graph.neighbors(v); },
        [&](Index u) {
          if (near_end[u]) return false;
          near_end[u] = 1;
          return true;
        },
        [](Index) {});
  }
  // The edges sorted by their smaller x; a vertex's candidates start within the longest
  // edge's reach of it.
  struct SortedEdge {
    float min_x, max_x;
    Index a, b;
  };
  std::vector<SortedEdge> edges;
  float longest = 0;
  for (const Edge& e : graph.edges()) {
    if (near_end[e.first] || near_end[e.second]) continue;
    const Vec3 &a = positions[e.first], &b = positions[e.second];
    edges.push_back({std::min(a[0], b[0]), std::max(a[0], b[0]), e.first, e.second});
    longest = std::max(longest, edges.back().max_x - edges.back().min_x);
  }
  std::sort(edges.begin(), edges.end(), [](const SortedEdge& u, const SortedEdge& v) {
    return std::tie(u.min_x, u.a, u.b) < std::tie(v.min_x, v.a, v.b);
  });
  const double min_cos = std::cos(detail::radians(45.0));
  std::vector<Index> mark(graph.slot_count(), kNone), frontier, scratch;
  // Whether v, whose own line runs on along `along`, lies along a line other than p's.
  const auto along_other_line = [&](Index v, const Vec3& along, Index p) {
    const Vec3& x = positions[v];
    auto it = std::lower_bound(edges.begin(), edges.end(), double(x[0]) - radius - longest,
                               [](const SortedEdge& e, double value) { return e.min_x < value; });
    for (; it != edges.end() && it->min_x <= x[0] + radius; ++it) {
      if (it->max_x < x[0] - radius) continue;
      if (mark[it->a] == p || mark[it->b] == p) continue;  // p's own line
      const Vec3 edge = positions[it->b] - positions[it->a];
      const double lengths = double(edge.norm()) * double(along.norm());
      if (!(lengths > 0) || std::abs(double(edge | along)) < min_cos * lengths) continue;
      if (distance_to_segment(x, positions[it->a], positions[it->b]) <= radius) return true;
    }
    return false;
  };
  // Decided on the graph as it is, then cut: the result does not depend on the ends' order.
  std::vector<Index> cut, tail;
  for (Index p : ends) {
    detail::mark_within_edges(graph, p, exclusion_hops, mark, p, frontier, scratch);
    Index previous = kNone, current = p;
    tail.clear();
    for (;;) {
      Index next = kNone;
      for (Index w : graph.neighbors(current))
        if (w != previous) next = w;
      if (next == kNone || !along_other_line(current, positions[next] - positions[current], p))
        break;
      tail.push_back(current);
      if (graph.degree(next) != 2) break;  // a junction, or the line's other end
      if (int(tail.size()) == max_tail) {
        if (along_other_line(next, positions[next] - positions[current], p)) tail.clear();
        break;
      }
      previous = current;
      current = next;
    }
    cut.insert(cut.end(), tail.begin(), tail.end());
  }
  std::size_t removed = 0;
  for (Index v : cut)
    if (graph.has_vertex(v)) {
      graph.remove_vertex(v);
      ++removed;
    }
  return removed;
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

  std::vector<Index> mark(graph.slot_count(), kNone), frontier, scratch;

  // Phase 1: pairs of ends, facing each other (direct) or with meeting rays (corner).
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const Index p = ends[i];
    detail::mark_within_edges(graph, p, exclusion_hops, mark, p, frontier, scratch);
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

  // The tails that lie on another line, often one that phase 1 has just joined; the ends
  // they leave join in phase 2. Phase 2 takes the ends and their directions on the graph
  // as phase 1 and the cut left it.
  // At most direction_edges + 1 vertices: well inside the part of its own line that
  // exclusion_hops marks.
  cut_doubled_tails(graph, parameters.doubled_tail_radius, parameters.direction_edges + 1,
                    exclusion_hops);
  {
    ends.clear();
    for (Index v : graph.vertices())
      if (graph.degree(v) == 1) ends.push_back(v);
    direction.assign(graph.slot_count(), Vec3(0, 0, 0));
    for (Index p : ends)
      direction[p] = end_direction(graph, positions, p, parameters.direction_edges);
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
    detail::mark_within_edges(graph, p, exclusion_hops, mark, p, frontier, scratch);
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
