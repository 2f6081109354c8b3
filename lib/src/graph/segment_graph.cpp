// Step 2 of Algorithm 1: G_all (section 2.3) and G_large_neighbors (section 2.6.4).
#include "featurelines/segment_graph.h"

#include "featurelines/errors.h"
#include "graph/graph_checks.h"
#include "internal/block_gather.h"
#include "internal/rings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace featurelines {

namespace {

void check_segment_graph_input(const std::vector<Vec3>& points, const IndexLists& one_rings,
                               const Segmentation& segmentation, int large_segment_size) {
  const std::size_t n = points.size();
  if (n == 0) throw InvalidInput("G_all: the point cloud is empty");
  if (large_segment_size < 0)
    throw InvalidInput("G_all: large_segment_size must be >= 0 (0: the mean segment size)");
  if (segmentation.segment_of_point.size() != n)
    throw InvalidInput("G_all: " + std::to_string(n) + " points but " +
                       std::to_string(segmentation.segment_of_point.size()) +
                       " segment labels");
  detail::check_index_lists(one_rings, n, n, "G_all: 1-rings");
  const std::size_t segments = segmentation.segment_count();
  if (segments == 0) throw InvalidInput("G_all: the segmentation has no segments");
  if (segments > std::numeric_limits<Index>::max())
    throw InvalidInput("G_all: too many segments");
  // The stored sizes must be the label counts: the threshold and the means rely on them.
  std::vector<Index> count(segments, 0);
  for (Index s : segmentation.segment_of_point) {
    if (s >= segments)
      throw InvalidInput("G_all: segment label " + std::to_string(s) + " is out of range");
    ++count[s];
  }
  for (std::size_t s = 0; s < segments; ++s) {
    if (count[s] != segmentation.segment_size[s])
      throw InvalidInput("G_all: segment " + std::to_string(s) + " has " +
                         std::to_string(count[s]) + " points but its size says " +
                         std::to_string(segmentation.segment_size[s]));
    if (count[s] == 0) throw InvalidInput("G_all: segment " + std::to_string(s) + " is empty");
  }
}

}  // namespace

Index mean_segment_size(const Segmentation& segmentation) {
  const std::size_t n = segmentation.segment_of_point.size();
  const std::size_t segments = segmentation.segment_count();
  if (segments == 0) return 0;
  return static_cast<Index>((n + segments - 1) / segments);
}

Index automatic_large_segment_size(const Segmentation& segmentation,
                                   std::size_t outlier_count) {
  const std::size_t surface_points = segmentation.segment_of_point.size() - outlier_count;
  const std::size_t surface_segments = segmentation.segment_count() - outlier_count;
  const Index mean =
      outlier_count == 0
          ? mean_segment_size(segmentation)
          : Index((surface_points + surface_segments - 1) /
                  std::max<std::size_t>(1, surface_segments));
  std::vector<Index> sizes = segmentation.segment_size;
  std::sort(sizes.begin(), sizes.end());
  // The outliers' one-point segments come first in this order: skip as many.
  const std::size_t half = surface_points / 2;
  std::size_t covered = 0;
  for (std::size_t i = std::min(outlier_count, sizes.size()); i < sizes.size(); ++i) {
    covered += sizes[i];
    // Never below 2: a threshold of 1 makes every segment large, no candidate at all (on
    // very noisy clouds most points are one-point segments, and the median point's too).
    if (covered > half) return std::min<Index>(mean, std::max<Index>(2, sizes[i] / 2));
  }
  return mean;
}

SegmentGraph build_segment_graph(const std::vector<Vec3>& points, const IndexLists& one_rings,
                                 const Segmentation& segmentation, int large_segment_size) {
  check_segment_graph_input(points, one_rings, segmentation, large_segment_size);
  const std::size_t n = points.size();
  const std::size_t segments = segmentation.segment_count();
  const auto& label = segmentation.segment_of_point;

  SegmentGraph g;
  g.size = segmentation.segment_size;

  // Representative point: the mean, summed in double so large segments lose no precision.
  std::vector<std::array<double, 3>> sum(segments, {0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = sum[label[i]];
    for (int c = 0; c < 3; ++c) s[c] += points[i][c];
  }
  g.representative_point.resize(segments);
  for (std::size_t s = 0; s < segments; ++s)
    for (int c = 0; c < 3; ++c)
      g.representative_point[s][c] = static_cast<float>(sum[s][c] / g.size[s]);

  g.large_segment_size = large_segment_size == 0 ? mean_segment_size(segmentation)
                                                 : static_cast<Index>(large_segment_size);
  g.is_large.resize(segments);
  for (std::size_t s = 0; s < segments; ++s) g.is_large[s] = g.size[s] >= g.large_segment_size;

  // Edges. "Two segments that contain at least one point with overlapping 1-ring
  // neighbourhood" is read as: a point of one segment has a point of the other in its
  // 1-ring (the 1-ring relation is not symmetric, either direction makes an edge). Every
  // 1-ring entry across a segment border gives one pair; sort + unique removes repeats,
  // so the work is proportional to the number of 1-ring entries (times a log).
  // The pairs are gathered, sorted and made unique per block of points in parallel (a
  // border repeats its pair many times), then once more over the blocks: the same set.
  std::vector<std::vector<std::uint64_t>> block_pairs = detail::gather_per_block<std::uint64_t>(
      n, [&](std::size_t first, std::size_t last, std::vector<std::uint64_t>& pairs) {
        for (std::size_t i = first; i < last; ++i) {
          const Index a = label[i];
          for (Index j : one_rings[i]) {
            const Index b = label[j];
            if (a == b) continue;
            const Index lo = std::min(a, b), hi = std::max(a, b);
            pairs.push_back((static_cast<std::uint64_t>(lo) << 32) | hi);
          }
        }
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      });
  std::vector<std::uint64_t> pairs = detail::concatenate(block_pairs);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  // Compressed rows, both directions. Pairs are sorted by (lo, hi): every list receives
  // its smaller neighbours (as hi, while lo < v is scanned) before its larger ones (as lo),
  // each run increasing, so the lists come out sorted without another sort.
  std::vector<Index> degree(segments, 0);
  for (std::uint64_t key : pairs) {
    ++degree[key >> 32];
    ++degree[key & 0xffffffffu];
  }
  g.neighbors.offsets.assign(segments + 1, 0);
  for (std::size_t s = 0; s < segments; ++s)
    g.neighbors.offsets[s + 1] = g.neighbors.offsets[s] + degree[s];
  g.neighbors.items.resize(g.neighbors.offsets.back());
  std::vector<Index> fill(g.neighbors.offsets.begin(), g.neighbors.offsets.end() - 1);
  for (std::uint64_t key : pairs) {
    const Index lo = static_cast<Index>(key >> 32), hi = static_cast<Index>(key & 0xffffffffu);
    g.neighbors.items[fill[lo]++] = hi;
    g.neighbors.items[fill[hi]++] = lo;
  }
  return g;
}

IndexLists find_large_neighbors(const SegmentGraph& g_all, int search_depth,
                                bool nearest_only) {
  detail::check_segment_graph(g_all);
  if (search_depth < 0)
    throw InvalidInput("G_large_neighbors: the search depth must be >= 0");
  const std::size_t segments = g_all.vertex_count();

  // Depth semantics: the large neighbours of a small segment s are the large segments
  // adjacent in G_all to s or to a small segment reached from s in at most `search_depth`
  // steps through small segments only (the search never passes through a large segment).
  // Depth 0: only the direct large neighbours of s. The paper's figure 14 needs >= 1: s
  // touches only small segments there, and n1, n2 are found through them.
  IndexLists result;
  result.offsets.reserve(segments + 1);
  // Visit stamps instead of a cleared set per segment: stamp[v] == s + 1 means seen from s.
  std::vector<Index> seen_small(segments, 0), seen_large(segments, 0);
  std::vector<Index> frontier, next, found;
  for (std::size_t s = 0; s < segments; ++s) {
    found.clear();
    if (!g_all.is_large[s]) {
      const Index stamp = static_cast<Index>(s + 1);
      seen_small[s] = stamp;
      frontier.assign(1, static_cast<Index>(s));
      for (int level = 0; !frontier.empty(); ++level) {
        // The paper's reading (nearest_only): the search goes one step further only while
        // nothing large has been found.
        if (nearest_only && !found.empty()) break;
        // Large neighbours are collected, never passed through; small ones form the next
        // ring while the depth allows.
        detail::next_ring(
            frontier, next, [&](Index v) { return g_all.neighbors[v]; },
            [&](Index, Index u) {
              if (g_all.is_large[u]) {
                if (seen_large[u] != stamp) {
                  seen_large[u] = stamp;
                  found.push_back(u);
                }
                return false;
              }
              if (level >= search_depth || seen_small[u] == stamp) return false;
              seen_small[u] = stamp;
              return true;
            });
      }
      std::sort(found.begin(), found.end());
    }
    result.append(found.begin(), found.end());
  }
  return result;
}

}  // namespace featurelines
