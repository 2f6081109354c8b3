// The mutable graph of steps 3 to 6 and its connected components.
#include "featurelines/feature_graph.h"


#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace featurelines {

namespace {

void check_slot(const std::vector<char>& present, Index v) {
  if (v >= present.size())
    throw std::logic_error("feature graph: vertex " + std::to_string(v) + " is out of range (" +
                           std::to_string(present.size()) + " slots)");
}

/// Removes `value` from a sorted list; returns whether it was there.
bool erase_sorted(std::vector<Index>& list, Index value) {
  auto it = std::lower_bound(list.begin(), list.end(), value);
  if (it == list.end() || *it != value) return false;
  list.erase(it);
  return true;
}

}  // namespace

FeatureGraph::FeatureGraph(std::size_t slot_count)
    : FeatureGraph(std::vector<Vec3>(slot_count, Vec3(0, 0, 0))) {}

FeatureGraph::FeatureGraph(std::vector<Vec3> positions)
    : adjacency_(positions.size()), present_(positions.size(), 0),
      positions_(std::move(positions)) {
  if (positions_.size() > std::numeric_limits<Index>::max())
    throw std::logic_error("feature graph: too many vertex slots");
}

void FeatureGraph::set_position(Index v, const Vec3& position) {
  check_slot(present_, v);
  positions_[v] = position;
}

void FeatureGraph::add_vertex(Index v) {
  check_slot(present_, v);
  if (present_[v]) return;
  present_[v] = 1;
  ++vertex_count_;
}

Index FeatureGraph::add_slot(const Vec3& position) {
  if (present_.size() >= std::numeric_limits<Index>::max())
    throw std::logic_error("feature graph: too many vertex slots");
  const Index v = static_cast<Index>(present_.size());
  adjacency_.emplace_back();
  present_.push_back(1);
  positions_.push_back(position);
  ++vertex_count_;
  return v;
}

void FeatureGraph::remove_vertex(Index v) {
  check_slot(present_, v);
  if (!present_[v]) return;
  for (Index u : adjacency_[v]) erase_sorted(adjacency_[u], v);
  edge_count_ -= adjacency_[v].size();
  // Release the memory too: removed vertices are never re-added in the pipeline.
  std::vector<Index>().swap(adjacency_[v]);
  present_[v] = 0;
  --vertex_count_;
}

void FeatureGraph::add_edge(Index a, Index b) {
  check_slot(present_, a);
  check_slot(present_, b);
  if (a == b)
    throw std::logic_error("feature graph: a loop edge at vertex " + std::to_string(a) +
                           " (the graph is simple)");
  add_vertex(a);
  add_vertex(b);
  auto& la = adjacency_[a];
  auto it = std::lower_bound(la.begin(), la.end(), b);
  if (it != la.end() && *it == b) return;
  la.insert(it, b);
  auto& lb = adjacency_[b];
  lb.insert(std::lower_bound(lb.begin(), lb.end(), a), a);
  ++edge_count_;
}

void FeatureGraph::remove_edge(Index a, Index b) {
  check_slot(present_, a);
  check_slot(present_, b);
  if (erase_sorted(adjacency_[a], b)) {
    erase_sorted(adjacency_[b], a);
    --edge_count_;
  }
}

bool FeatureGraph::has_edge(Index a, Index b) const {
  if (a >= present_.size() || b >= present_.size()) return false;
  // Search the shorter list: both are sorted.
  const auto& l = adjacency_[a].size() <= adjacency_[b].size() ? adjacency_[a] : adjacency_[b];
  const Index other = adjacency_[a].size() <= adjacency_[b].size() ? b : a;
  return std::binary_search(l.begin(), l.end(), other);
}

std::vector<Index> FeatureGraph::vertices() const {
  std::vector<Index> result;
  result.reserve(vertex_count_);
  for (std::size_t v = 0; v < present_.size(); ++v)
    if (present_[v]) result.push_back(static_cast<Index>(v));
  return result;
}

std::vector<Edge> FeatureGraph::edges() const {
  std::vector<Edge> result;
  result.reserve(edge_count_);
  // Increasing a, then increasing b (sorted lists): the result is sorted.
  for (std::size_t a = 0; a < adjacency_.size(); ++a)
    for (Index b : adjacency_[a])
      if (b > a) result.emplace_back(static_cast<Index>(a), b);
  return result;
}

std::vector<Index> connected_components(const FeatureGraph& graph, std::size_t* count) {
  constexpr Index none = std::numeric_limits<Index>::max();
  std::vector<Index> component(graph.slot_count(), none);
  std::vector<Index> stack;
  Index next = 0;
  // Seeds in increasing order, so ids follow the smallest vertex of each component.
  for (std::size_t s = 0; s < graph.slot_count(); ++s) {
    const Index seed = static_cast<Index>(s);
    if (!graph.has_vertex(seed) || component[seed] != none) continue;
    component[seed] = next;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const Index v = stack.back();
      stack.pop_back();
      for (Index u : graph.neighbors(v))
        if (component[u] == none) {
          component[u] = next;
          stack.push_back(u);
        }
    }
    ++next;
  }
  if (count) *count = next;
  return component;
}

}  // namespace featurelines
