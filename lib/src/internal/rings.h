// Private to the library: breadth-first search ring by ring, the neighbourhood walk of
// several stages (the points within r 1-ring steps, the vertices within h graph edges, the
// large segments within a search depth, the shortest detour round an edge).
#pragma once

#include "featurelines/types.h"

#include <vector>

namespace featurelines::detail {

/// One ring of the walk: for each vertex v of `frontier`, in order, each neighbour u in
/// list order; if joins(v, u) is true (the caller marks u there) u joins the next ring.
/// On return `frontier` holds that next ring. neighbors_of(v) returns an iterable range
/// (return a reference for a container, or it is copied). `next` is scratch. For searches
/// that stop between rings or look at the edge a neighbour is reached by.
template <class NeighborsOf, class Joins>
void next_ring(std::vector<Index>& frontier, std::vector<Index>& next,
               NeighborsOf&& neighbors_of, Joins&& joins) {
  next.clear();
  for (Index v : frontier)
    for (Index u : neighbors_of(v))
      if (joins(v, u)) next.push_back(u);
  frontier.swap(next);
}

/// Walks `rings` rings out from `frontier` (ring 0, already marked by the caller): for each
/// ring, the vertices of the previous one in their order, each one's neighbours in list
/// order; a neighbour for which first_time(u) is true (the caller marks it there) joins the
/// next ring and is passed to visit(u). So every vertex within `rings` steps is visited
/// once, in an order fixed by the lists alone. neighbors_of as for next_ring. On return
/// `frontier` holds the last ring.
template <class NeighborsOf, class FirstTime, class Visit>
void walk_rings(std::vector<Index>& frontier, std::vector<Index>& next, int rings,
                NeighborsOf&& neighbors_of, FirstTime&& first_time, Visit&& visit) {
  for (int ring = 0; ring < rings && !frontier.empty(); ++ring)
    next_ring(frontier, next, neighbors_of, [&](Index, Index u) {
      if (!first_time(u)) return false;
      visit(u);
      return true;
    });
}

}  // namespace featurelines::detail
