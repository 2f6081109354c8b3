// Entry checks shared by the graph stages (steps 2 to 6). Private to the library.
#pragma once

#include "featurelines/errors.h"
#include "featurelines/segment_graph.h"

#include "internal/index_checks.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace featurelines::detail {

/// G_all is consistent: parallel arrays of one length, sorted symmetric neighbour lists
/// without loops, finite representative points.
inline void check_segment_graph(const SegmentGraph& g) {
  const std::size_t n = g.vertex_count();
  if (g.representative_point.size() != n || g.is_large.size() != n)
    throw InvalidInput("G_all: representative_point, size and is_large differ in length");
  check_index_lists(g.neighbors, n, n, "G_all neighbours");
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3& p = g.representative_point[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InvalidInput("G_all: segment " + std::to_string(v) +
                         " has a non-finite representative point");
    const IndexRange list = g.neighbors[v];
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Index u = list[i];
      if (u == v)
        throw InvalidInput("G_all: segment " + std::to_string(v) + " is its own neighbour");
      if (i > 0 && list[i - 1] >= u)
        throw InvalidInput("G_all: neighbours of segment " + std::to_string(v) +
                           " are not sorted and unique");
      const IndexRange back = g.neighbors[u];
      if (!std::binary_search(back.begin(), back.end(), static_cast<Index>(v)))
        throw InvalidInput("G_all: the neighbour relation is not symmetric at segments " +
                           std::to_string(v) + " and " + std::to_string(u));
    }
  }
}

}  // namespace featurelines::detail
