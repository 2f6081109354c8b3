// Step 3 of Algorithm 1: the pruned minimum spanning tree (sections 2.4 and 3).
#include "featurelines/pruned_mst.h"

#include "graph/graph_checks.h"
#include "internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace featurelines {

namespace {

/// An edge offered to Prim's heap. The order is total and depends only on the edge, so
/// the spanning tree is unique and independent of where Prim starts:
/// (tier, weight, lower end, higher end). Tier 1, every edge touching a large segment, is
/// heavier than any small-small edge without having to pick a numeric "large" weight; a
/// zero distance gives an infinite reciprocal weight, still in tier 0.
struct Candidate {
  int tier;
  double weight;
  Index lo, hi;
  Index to;  ///< the end outside the tree when the edge was offered
};

struct HeavierFirst {
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.tier != b.tier) return a.tier > b.tier;
    if (a.weight != b.weight) return a.weight > b.weight;
    if (a.lo != b.lo) return a.lo > b.lo;
    return a.hi > b.hi;
  }
};

using detail::distance;

}  // namespace

FeatureGraph pruned_minimum_spanning_tree(const SegmentGraph& g_all) {
  return pruned_minimum_spanning_tree(g_all, MstWeights::reciprocal_distance);
}

FeatureGraph pruned_minimum_spanning_tree(const SegmentGraph& g_all, MstWeights weights) {
  detail::check_segment_graph(g_all);
  const std::size_t n = g_all.vertex_count();
  FeatureGraph result(g_all.representative_point);
  for (std::size_t v = 0; v < n; ++v)
    if (!g_all.is_large[v]) result.add_vertex(static_cast<Index>(v));

  auto make_candidate = [&](Index from, Index to) {
    Candidate c;
    c.lo = std::min(from, to);
    c.hi = std::max(from, to);
    c.to = to;
    if (g_all.is_large[from] || g_all.is_large[to]) {
      c.tier = 1;
      c.weight = 0.0;
    } else {
      c.tier = 0;
      const double d =
          distance(g_all.representative_point[from], g_all.representative_point[to]);
      if (weights == MstWeights::euclidean_distance)
        c.weight = d;
      else
        c.weight = d > 0.0 ? 1.0 / d : std::numeric_limits<double>::infinity();
    }
    return c;
  };

  // Lazy Prim with a binary heap; every tree edge between two small segments is kept,
  // every tree edge touching a large segment is dropped with the large vertex (the
  // pruning). A disconnected G_all gives a forest: a new root is the smallest vertex not
  // yet reached.
  std::vector<char> in_tree(n, 0);
  std::priority_queue<Candidate, std::vector<Candidate>, HeavierFirst> heap;
  auto enter = [&](Index v) {
    in_tree[v] = 1;
    for (Index u : g_all.neighbors[v])
      if (!in_tree[u]) heap.push(make_candidate(v, u));
  };
  for (std::size_t root = 0; root < n; ++root) {
    if (in_tree[root]) continue;
    enter(static_cast<Index>(root));
    while (!heap.empty()) {
      const Candidate c = heap.top();
      heap.pop();
      if (in_tree[c.to]) continue;
      if (c.tier == 0) result.add_edge(c.lo, c.hi);
      enter(c.to);
    }
  }
  return result;
}

}  // namespace featurelines
