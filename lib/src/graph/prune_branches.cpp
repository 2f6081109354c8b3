// Step 4 of Algorithm 1: pruning short branches, Algorithm 2 of the paper (section 2.5).
#include "featurelines/prune_branches.h"

#include "graph/branch_search.h"
#include "featurelines/errors.h"

#include <algorithm>
#include <string>

namespace featurelines {

namespace detail {

// Simple paths are enumerated depth first with an on-path mark (the "visited set" that
// keeps a path simple when the graph has cycles, as after grow and connect), and the
// search stops as soon as a path of `cap` edges exists. In a tree this visits each vertex
// of the branch at most once. On a graph with cycles the number of simple paths grows
// exponentially with the cap (the longest simple path is NP-hard), so the enumeration has
// a fixed work budget: enough for every small cap (LONG_BRANCH 5 with vertex degrees up to
// 8; the clouds of the tests and benchmarks need at most 130 steps), far too little to
// matter for the running time. When it runs out, the depth is the
// longer of the best path found so far and the deepest path of a depth-first tree of the
// branch (each vertex visited once: linear time). Both are simple paths, so the depth is
// never overstated; on a tree the second is exact.
int BranchDepthSearch::depth(const FeatureGraph& graph, Index from, Index first, int cap) {
  constexpr std::size_t work_budget = std::size_t(1) << 12;
  int best = 1;  // the edge (from, first) itself
  if (cap <= 1) return 1;
  on_path_[from] = 1;
  on_path_[first] = 1;
  stack_.assign(1, Frame{first, 0});
  std::size_t work = 0;
  bool exhausted = false;
  while (!stack_.empty()) {
    const Index v = stack_.back().vertex;
    const auto& adjacent = graph.neighbors(v);
    if (stack_.back().next == adjacent.size()) {
      on_path_[v] = 0;
      stack_.pop_back();
      continue;
    }
    const Index u = adjacent[stack_.back().next++];
    if (on_path_[u]) continue;
    if (++work > work_budget) {
      exhausted = true;
      break;
    }
    on_path_[u] = 1;
    stack_.push_back(Frame{u, 0});
    best = std::max(best, static_cast<int>(stack_.size()));  // edges = path vertices - 1
    if (best >= cap) break;
  }
  for (const Frame& f : stack_) on_path_[f.vertex] = 0;
  stack_.clear();
  if (exhausted) best = std::max(best, depth_first_tree_depth(graph, from, first, cap));
  on_path_[from] = 0;
  return std::min(best, cap);
}

// The marks stay set until the end (each vertex is entered once), then are cleared
// through the list of entered vertices; `from` is marked by the caller.
int BranchDepthSearch::depth_first_tree_depth(const FeatureGraph& graph, Index from,
                                              Index first, int cap) {
  int best = 1;
  entered_.assign(1, first);
  on_path_[first] = 1;
  stack_.assign(1, Frame{first, 0});
  while (!stack_.empty() && best < cap) {
    const Index v = stack_.back().vertex;
    const auto& adjacent = graph.neighbors(v);
    if (stack_.back().next == adjacent.size()) {
      stack_.pop_back();
      continue;
    }
    const Index u = adjacent[stack_.back().next++];
    if (on_path_[u]) continue;
    on_path_[u] = 1;
    entered_.push_back(u);
    stack_.push_back(Frame{u, 0});
    best = std::max(best, static_cast<int>(stack_.size()));
  }
  for (Index v : entered_) on_path_[v] = 0;
  on_path_[from] = 1;
  stack_.clear();
  entered_.clear();
  return best;
}

}  // namespace detail

int branch_depth(const FeatureGraph& graph, Index from, Index first, int cap) {
  if (cap < 1) throw InvalidInput("branch_depth: the cap must be >= 1");
  if (from >= graph.slot_count() || first >= graph.slot_count() ||
      !graph.has_edge(from, first))
    throw InvalidInput("branch_depth: (" + std::to_string(from) + ", " +
                       std::to_string(first) + ") is not an edge of the graph");
  detail::BranchDepthSearch search(graph.slot_count());
  return search.depth(graph, from, first, cap);
}

namespace {

/// Removes the branch that leaves p through u: the edge (p, u) and every edge among the
/// vertices reached from u without passing through p. Its vertices stay, isolated. If
/// that part reaches back to a neighbour of p whose branch is kept (a cycle through p),
/// it is not a pendant branch: only the edge (p, u) is cut, which opens the cycle instead
/// of deleting what is kept.
void remove_branch(FeatureGraph& graph, Index p, Index u, const std::vector<Index>& kept,
                   std::vector<Index>& mark, Index stamp, std::vector<Index>& part) {
  part.assign(1, u);
  mark[u] = stamp;
  mark[p] = stamp;
  for (std::size_t i = 0; i < part.size(); ++i)
    for (Index x : graph.neighbors(part[i]))
      if (mark[x] != stamp) {
        mark[x] = stamp;
        part.push_back(x);
      }
  const bool reaches_kept = std::any_of(kept.begin(), kept.end(),
                                        [&](Index w) { return mark[w] == stamp; });
  graph.remove_edge(p, u);
  if (reaches_kept) return;
  std::vector<Index> adjacent;
  for (Index v : part) {
    adjacent = graph.neighbors(v);
    for (Index x : adjacent)
      if (x != p) graph.remove_edge(v, x);
  }
}

}  // namespace

// Algorithm 2. Vertices are visited once each, in increasing index order, on the graph as
// the earlier removals left it: the depths at p are computed when p is visited (so they
// reflect every removal made before), then all of p's decisions are applied together.
// Only vertices with more than two incident edges at that moment are treated.
FeatureGraph prune_short_branches(FeatureGraph graph, int long_branch) {
  if (long_branch < 1) throw InvalidInput("prune_short_branches: LONG_BRANCH must be >= 1");
  const std::size_t slots = graph.slot_count();
  detail::BranchDepthSearch search(slots);
  std::vector<Index> mark(slots, 0), part, adjacent, kept, removed;
  std::vector<int> depth;
  Index stamp = 0;
  for (std::size_t s = 0; s < slots; ++s) {
    const Index p = static_cast<Index>(s);
    if (!graph.has_vertex(p) || graph.degree(p) <= 2) continue;
    adjacent = graph.neighbors(p);
    depth.resize(adjacent.size());
    // The cap long_branch is enough: long branches only need to be recognised as long,
    // short ones (depth < cap) are measured exactly.
    for (std::size_t i = 0; i < adjacent.size(); ++i)
      depth[i] = search.depth(graph, p, adjacent[i], long_branch);
    const auto long_count = std::count_if(depth.begin(), depth.end(),
                                          [&](int d) { return d >= long_branch; });
    const auto short_count = static_cast<std::ptrdiff_t>(adjacent.size()) - long_count;
    kept.clear();
    removed.clear();
    if (long_count >= 2) {
      for (std::size_t i = 0; i < adjacent.size(); ++i)
        (depth[i] >= long_branch ? kept : removed).push_back(adjacent[i]);
    } else if (long_count == 1 && short_count >= 2) {
      // Keep the deepest short branch; on a tie the one through the smallest neighbour.
      std::size_t deepest = adjacent.size();
      for (std::size_t i = 0; i < adjacent.size(); ++i)
        if (depth[i] < long_branch && (deepest == adjacent.size() || depth[i] > depth[deepest]))
          deepest = i;
      for (std::size_t i = 0; i < adjacent.size(); ++i)
        (depth[i] >= long_branch || i == deepest ? kept : removed).push_back(adjacent[i]);
    } else {
      continue;
    }
    for (Index u : removed) {
      if (!graph.has_edge(p, u)) continue;  // already gone with an earlier branch (cycle)
      if (++stamp == 0) {  // wrapped: restart the stamps
        std::fill(mark.begin(), mark.end(), 0);
        stamp = 1;
      }
      remove_branch(graph, p, u, kept, mark, stamp, part);
    }
  }
  return graph;
}

}  // namespace featurelines
