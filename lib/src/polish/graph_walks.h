// Private to step 7: small walks over the line graph that several items share.
#pragma once

#include "featurelines/feature_graph.h"

#include "internal/rings.h"

#include <vector>

namespace featurelines::detail {

/// The vertex after `current` along its chain, coming from `previous` (`current` has
/// degree 2).
inline Index next_along_chain(const FeatureGraph& graph, Index previous, Index current) {
  const std::vector<Index>& nb = graph.neighbors(current);
  return nb[0] == previous ? nb[1] : nb[0];
}

/// Sets mark[u] = stamp for every vertex u at most `hops` edges from `p` (p included): the
/// part of the graph a join from p must not reach, or it would close a small loop.
/// `frontier` and `next` are scratch.
inline void mark_within_edges(const FeatureGraph& graph, Index p, int hops,
                              std::vector<Index>& mark, Index stamp,
                              std::vector<Index>& frontier, std::vector<Index>& next) {
  frontier.assign(1, p);
  mark[p] = stamp;
  walk_rings(
      frontier, next, hops,
      [&graph](Index v) -> const std::vector<Index>& { return graph.neighbors(v); },
      [&](Index u) {
        if (mark[u] == stamp) return false;
        mark[u] = stamp;
        return true;
      },
      [](Index) {});
}

}  // namespace featurelines::detail
