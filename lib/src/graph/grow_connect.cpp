// Step 5 of Algorithm 1: removal of wrong endings (Algorithm 3, section 2.6.3) and the grow
// and connect algorithm (sections 2.6.1, 2.6.2 and 2.6.4).
#include "featurelines/grow_connect.h"

#include "graph/branch_search.h"
#include "featurelines/errors.h"
#include "graph/graph_checks.h"
#include "internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace featurelines {

namespace {

constexpr double half_pi = detail::kPi / 2;

// angle_between gives kNoAngle (< 0) when one vector has zero length (coincident
// representative points): no angle, so no rule fires on it (the callers skip a negative
// angle) and it is the least preferred candidate (the largest angle wins).
using detail::angle_between;
using detail::distance;

}  // namespace

FeatureGraph remove_wrong_endings(FeatureGraph graph, int long_branch) {
  if (long_branch < 1) throw InvalidInput("remove_wrong_endings: LONG_BRANCH must be >= 1");
  // Only edges are removed below, so the positions stay where they are.
  const std::vector<Vec3>& positions = graph.positions();
  const std::size_t slots = graph.slot_count();
  detail::BranchDepthSearch search(slots);
  std::vector<Index> tail;
  for (std::size_t s = 0; s < slots; ++s) {
    const Index p = static_cast<Index>(s);
    if (!graph.has_vertex(p) || graph.degree(p) != 2) continue;
    const Vec3& at = positions[p];

    // Rule 1: a short tail that folds back. At most one side can qualify, since the tail
    // must be strictly shorter than the other side.
    bool removed = false;
    for (int side = 0; side < 2 && !removed; ++side) {
      const Index first = graph.neighbors(p)[side];
      const Index line = graph.neighbors(p)[1 - side];
      // Walk the chain p -> first -> ... while it has degree 2, at most long_branch - 1
      // edges; back at p means a cycle, not a tail.
      tail.assign({p, first});
      bool is_tail = true;
      while (graph.degree(tail.back()) == 2) {
        if (static_cast<int>(tail.size()) - 1 >= long_branch) break;
        const auto& adjacent = graph.neighbors(tail.back());
        const Index next = adjacent[0] == tail[tail.size() - 2] ? adjacent[1] : adjacent[0];
        if (next == p) {
          is_tail = false;
          break;
        }
        tail.push_back(next);
      }
      const int n = static_cast<int>(tail.size()) - 1;
      if (!is_tail || graph.degree(tail.back()) != 1 || n >= long_branch) continue;
      if (search.depth(graph, p, line, n + 1) <= n) continue;  // the other side is no deeper
      const Index w = tail.back();
      const double eps = angle_between(positions[line] - at, positions[first] - at);
      const double eta = angle_between(at - positions[line], positions[w] - at);
      if (eps < 0.0 || eta < 0.0) continue;
      if (eps < half_pi && eta >= half_pi) {
        for (std::size_t i = 0; i + 1 < tail.size(); ++i) graph.remove_edge(tail[i], tail[i + 1]);
        removed = true;
      }
    }
    if (removed) continue;

    // Rule 2: both branches have depth exactly 1 (both neighbours are endpoints) and the
    // two edges make a sharp angle: remove the longer edge, so the closer neighbour stays.
    const Index a = graph.neighbors(p)[0], b = graph.neighbors(p)[1];
    if (graph.degree(a) != 1 || graph.degree(b) != 1) continue;
    const double eps = angle_between(positions[a] - at, positions[b] - at);
    if (eps < 0.0 || eps >= half_pi) continue;
    const double da = distance(at, positions[a]), db = distance(at, positions[b]);
    graph.remove_edge(p, da > db ? a : b);  // a < b: on a tie the larger index goes
  }
  return graph;
}

namespace {

/// The grow and connect state: sorted large-neighbour lists, their inverse (for each large
/// segment, the small segments that list it) and scratch marks, built once.
class GrowConnect {
 public:
  GrowConnect(FeatureGraph& graph, const SegmentGraph& g_all, const IndexLists& large_neighbors,
              double max_length)
      : graph_(graph), g_all_(g_all), max_length_(max_length),
        seen_(graph.slot_count(), 0) {
    const std::size_t n = g_all.vertex_count();
    // Normalise the lists (sorted, unique): the intersection tests below rely on it.
    large_.offsets.reserve(n + 1);
    std::vector<Index> list;
    for (std::size_t v = 0; v < n; ++v) {
      const IndexRange r = large_neighbors[v];
      list.assign(r.begin(), r.end());
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      large_.append(list.begin(), list.end());
    }
    // Inverse lists by counting sort; filled in increasing small-segment order.
    inverse_.offsets.assign(n + 1, 0);
    for (Index l : large_.items) ++inverse_.offsets[l + 1];
    for (std::size_t l = 0; l < n; ++l) inverse_.offsets[l + 1] += inverse_.offsets[l];
    inverse_.items.resize(large_.items.size());
    std::vector<Index> fill(inverse_.offsets.begin(), inverse_.offsets.end() - 1);
    for (std::size_t v = 0; v < n; ++v)
      for (Index l : large_[v]) inverse_.items[fill[l]++] = static_cast<Index>(v);
  }

  void run() {
    const std::size_t slots = graph_.slot_count();
    // An endpoint that once found no isolated vertex to grow to never will: the conditions
    // depend only on G_all, and isolated vertices only disappear.
    std::vector<char> cannot_grow(slots, 0);
    // Connect pairs of endpoints that were both endpoints in the last connect pass were
    // checked then and failed (the conditions are static), so only pairs with a new
    // endpoint (a vertex grown to since) need checking. Same result, less work.
    std::vector<char> fresh(slots, 1);
    std::vector<Index> endpoints;
    // Terminates: every grow turns an isolated vertex into a non-isolated one for good,
    // every connect turns two endpoints into degree-2 vertices, and no edge is removed.
    for (bool changed = true; changed;) {
      changed = false;
      // Grow: every endpoint grows at most one step, then connecting is tried, so that a
      // line does not grow past its closure (section 2.6).
      collect_endpoints(endpoints);
      for (Index e : endpoints) {
        if (cannot_grow[e] || graph_.degree(e) != 1) continue;
        const Index target = best_candidate(e, /*isolated=*/true, fresh);
        if (target == none) {
          cannot_grow[e] = 1;
          continue;
        }
        graph_.add_edge(e, target);
        fresh[target] = 1;
        changed = true;
      }
      // Connect.
      collect_endpoints(endpoints);
      for (Index p : endpoints) {
        if (graph_.degree(p) != 1) continue;
        const Index q = best_candidate(p, /*isolated=*/false, fresh);
        if (q == none) continue;
        graph_.add_edge(p, q);
        changed = true;
      }
      for (Index p : endpoints) fresh[p] = 0;
    }
    for (Index v : graph_.vertices())
      if (graph_.degree(v) == 0) graph_.remove_vertex(v);
  }

 private:
  static constexpr Index none = static_cast<Index>(-1);

  void collect_endpoints(std::vector<Index>& out) const {
    out.clear();
    for (std::size_t v = 0; v < graph_.slot_count(); ++v)
      if (graph_.has_vertex(static_cast<Index>(v)) && graph_.degree(static_cast<Index>(v)) == 1)
        out.push_back(static_cast<Index>(v));
  }

  std::size_t common_count(IndexRange a, IndexRange b) const {
    std::size_t count = 0;
    for (auto i = a.begin(), j = b.begin(); i != a.end() && j != b.end();) {
      if (*i < *j) ++i;
      else if (*j < *i) ++j;
      else ++count, ++i, ++j;
    }
    return count;
  }

  bool adjacent_in_g_all(Index a, Index b) const {
    const IndexRange r = g_all_.neighbors[a];
    return std::binary_search(r.begin(), r.end(), b);
  }

  /// Case 2 (grow 2.6.1, connect 2.6.2), given exactly one common large neighbour: another
  /// large neighbour of `a` is a G_all neighbour of another large neighbour of `b`. (With
  /// one common neighbour, "another" on each side is simply "not common".)
  bool separates_neighboring_pair(IndexRange la, IndexRange lb) const {
    for (Index d : la) {
      if (std::binary_search(lb.begin(), lb.end(), d)) continue;
      for (Index e : lb) {
        if (std::binary_search(la.begin(), la.end(), e)) continue;
        if (adjacent_in_g_all(d, e)) return true;
      }
    }
    return false;
  }

  /// The best vertex for the endpoint `e` to grow to (isolated) or to connect with (another
  /// endpoint): case 1 (two common large neighbours) before case 2, then the largest angle
  /// at e between its edge and the new edge, then the smallest index. Candidates are the
  /// vertices listed under e's large neighbours in G_large_neighbors (section 2.6.4).
  Index best_candidate(Index e, bool isolated, const std::vector<char>& fresh) {
    if (++stamp_ == 0) {
      std::fill(seen_.begin(), seen_.end(), 0);
      stamp_ = 1;
    }
    seen_[e] = stamp_;
    const IndexRange le = large_[e];
    const Vec3& at = g_all_.representative_point[e];
    const Vec3 along = g_all_.representative_point[graph_.neighbors(e)[0]] - at;
    Index best[2] = {none, none};
    double best_angle[2] = {0.0, 0.0};
    for (Index l : le)
      for (Index c : inverse_[l]) {
        if (seen_[c] == stamp_) continue;
        seen_[c] = stamp_;
        if (!graph_.has_vertex(c)) continue;
        if (isolated) {
          if (graph_.degree(c) != 0) continue;
        } else {
          if (graph_.degree(c) != 1 || graph_.has_edge(e, c) || (!fresh[e] && !fresh[c]))
            continue;
        }
        const IndexRange lc = large_[c];
        const std::size_t common = common_count(le, lc);
        int which;
        if (common >= 2) which = 0;
        else if (common == 1 && separates_neighboring_pair(le, lc)) which = 1;
        else continue;
        const Vec3& to = g_all_.representative_point[c];
        if (max_length_ > 0.0 && distance(at, to) > max_length_) continue;
        const double angle = angle_between(along, to - at);
        // Candidates come in no particular order: compare by (angle, index) only.
        if (best[which] == none || angle > best_angle[which] ||
            (angle == best_angle[which] && c < best[which])) {
          best[which] = c;
          best_angle[which] = angle;
        }
      }
    return best[0] != none ? best[0] : best[1];
  }

  FeatureGraph& graph_;
  const SegmentGraph& g_all_;
  double max_length_;
  IndexLists large_, inverse_;
  std::vector<Index> seen_;
  Index stamp_ = 0;
};

}  // namespace

FeatureGraph grow_and_connect(FeatureGraph graph, const SegmentGraph& g_all,
                              const IndexLists& large_neighbors) {
  return grow_and_connect(std::move(graph), g_all, large_neighbors, 0.0);
}

FeatureGraph grow_and_connect(FeatureGraph graph, const SegmentGraph& g_all,
                              const IndexLists& large_neighbors, double max_new_edge_factor) {
  detail::check_segment_graph(g_all);
  const std::size_t n = g_all.vertex_count();
  if (graph.slot_count() != n)
    throw std::logic_error("grow_and_connect: the graph has " + std::to_string(graph.slot_count()) +
                           " vertex slots but G_all has " + std::to_string(n) + " segments");
  detail::check_index_lists(large_neighbors, n, n, "grow_and_connect: G_large_neighbors");
  if (!std::isfinite(max_new_edge_factor) || max_new_edge_factor < 0.0)
    throw InvalidInput("grow_and_connect: max_new_edge_factor must be finite and >= 0");

  double max_length = 0.0;  // no limit
  if (max_new_edge_factor > 0.0) {
    std::vector<double> lengths;
    for (const Edge& e : graph.edges())
      lengths.push_back(distance(g_all.representative_point[e.first],
                                 g_all.representative_point[e.second]));
    if (!lengths.empty()) {
      auto mid = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
      std::nth_element(lengths.begin(), mid, lengths.end());
      // A graph of zero-length edges would forbid everything; keep a positive limit.
      max_length = std::max(*mid * max_new_edge_factor, std::numeric_limits<double>::min());
    }
  }
  GrowConnect state(graph, g_all, large_neighbors, max_length);
  state.run();
  return graph;
}

}  // namespace featurelines
