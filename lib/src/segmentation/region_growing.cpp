// Region growing (section 2.2): the first-order segmentation of Vanco et al., grown
// breadth-first over the 1-ring adjacency.
#include "featurelines/errors.h"
#include "featurelines/segmentation.h"

#include "internal/angle_checks.h"
#include "internal/block_gather.h"
#include "internal/geometry.h"
#include "internal/index_checks.h"
#include "internal/large_buffers.h"
#include "internal/parallel.h"
#include "internal/splitmix64.h"
#include "segmentation/ranked.h"

#include <algorithm>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace featurelines {
namespace {

constexpr Index kUnassigned = std::numeric_limits<Index>::max();

// The seeds come from splitmix64, the same on every platform and standard library
// (std::shuffle is not).
using detail::SplitMix64;

/// The order in which points are offered as seeds: a Fisher-Yates shuffle, so that
/// "a random point not yet in a segment" is the first unassigned one of this order.
std::vector<Index> seed_order(std::size_t n, std::uint64_t seed) {
  std::vector<Index> order = detail::large_vector<Index>(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = Index(i);
  SplitMix64 random(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[random.below(i)]);
  return order;
}

/// The 1-ring relation is not symmetric (q in the 1-ring of p does not imply the reverse),
/// so the growing walks the union of both directions. Row p, in the order of the plain
/// serial construction on the input order ("for each p, for each q of its 1-ring, append
/// q to row p and p to row q"), each point once, at its first place:
///   1. the points before p in the input order whose 1-ring holds p, by input order;
///   2. the 1-ring of p (sorted by rank), less those already in part 1;
///   3. the points after p whose 1-ring holds p but that are not in the 1-ring of p.
/// The breadth-first growing takes only the first occurrence of a point in a row into
/// account (a later one meets it assigned, or fails the same test again), so the rows
/// without repeats grow the same segments as the serial ones with. `rank` (null: the
/// identity) gives the input order of points stored in another order; the 1-rings are
/// sorted by it.
///
/// Most pairs are mutual (q in the 1-ring of p and p in that of q); only the one-sided
/// ones need a list of their own ("incoming"), so the rows are built in parallel, point by
/// point, without the serial pass over every pair.
IndexLists symmetric_adjacency(const IndexLists& one_rings, const Index* rank) {
  const std::size_t n = one_rings.size();
  const std::int64_t count = std::int64_t(n);
  const bool parallel = count > detail::parallel_minimum();
  const auto rank_of = [rank](Index q) { return rank ? rank[q] : q; };
  const auto holds = [&one_rings](Index q, Index p) {
    for (Index r : one_rings[q])
      if (r == p) return true;
    return false;
  };

  // Which 1-ring entries are mutual, and the one-sided pairs (p holds q, q does not hold
  // p), gathered per block of points so that their order does not depend on the schedule.
  std::vector<char> mutual = detail::large_vector<char>(one_rings.items.size());
  std::vector<std::vector<std::pair<Index, Index>>> one_sided =  // (q, p)
      detail::gather_per_block<std::pair<Index, Index>>(
          n, [&](std::size_t first, std::size_t last, std::vector<std::pair<Index, Index>>& out) {
            for (std::size_t p = first; p < last; ++p)
              for (Index e = one_rings.offsets[p]; e < one_rings.offsets[p + 1]; ++e) {
                const Index q = one_rings.items[e];
                mutual[e] = holds(q, Index(p));
                if (!mutual[e]) out.emplace_back(q, Index(p));
              }
          });
  IndexLists incoming;  // row q: the points holding q that q does not hold, by rank
  incoming.offsets = detail::large_vector<Index>(n + 1, 0);
  for (const auto& pairs : one_sided)
    for (const auto& [q, p] : pairs) ++incoming.offsets[std::size_t(q) + 1];
  for (std::size_t p = 0; p < n; ++p) incoming.offsets[p + 1] += incoming.offsets[p];
  incoming.items.resize(incoming.offsets[n]);
  {
    std::vector<Index> fill(incoming.offsets.begin(), incoming.offsets.end() - 1);
    for (const auto& pairs : one_sided)
      for (const auto& [q, p] : pairs) incoming.items[fill[q]++] = p;
  }
  std::vector<std::vector<std::pair<Index, Index>>>().swap(one_sided);

  IndexLists adjacency;
  adjacency.offsets = detail::large_vector<Index>(n + 1, 0);
  for (std::size_t p = 0; p < n; ++p)
    adjacency.offsets[p + 1] = adjacency.offsets[p] + Index(one_rings[p].size()) +
                               (incoming.offsets[p + 1] - incoming.offsets[p]);
  detail::reserve_large(adjacency.items, adjacency.offsets[n]);
  adjacency.items.resize(adjacency.offsets[n]);
  const auto by_rank = [&rank_of](Index a, Index b) { return rank_of(a) < rank_of(b); };
#pragma omp parallel for schedule(static) if (parallel)
  for (std::int64_t pi = 0; pi < count; ++pi) {
    const Index p = Index(pi);
    const Index rank_p = rank_of(p);
    Index* in_first = incoming.items.data() + incoming.offsets[p];
    Index* in_last = incoming.items.data() + incoming.offsets[p + 1];
    std::sort(in_first, in_last, by_rank);
    const Index ring_first = one_rings.offsets[p], ring_last = one_rings.offsets[p + 1];
    const Index* ring = one_rings.items.data();
    Index* out = adjacency.items.data() + adjacency.offsets[p];
    // Part 1: the mutual ring members and the incoming ones before p, merged by rank.
    Index r = ring_first;
    Index* in = in_first;
    while (true) {
      while (r != ring_last && rank_of(ring[r]) < rank_p && !mutual[r]) ++r;
      const bool ring_next = r != ring_last && rank_of(ring[r]) < rank_p;
      const bool in_next = in != in_last && rank_of(*in) < rank_p;
      if (!ring_next && !in_next) break;
      if (ring_next && (!in_next || rank_of(ring[r]) < rank_of(*in)))
        *out++ = ring[r++];
      else
        *out++ = *in++;
    }
    // Part 2: the rest of the ring. Part 3: the incoming ones after p.
    for (Index e = ring_first; e != ring_last; ++e)
      if (!(mutual[e] && rank_of(ring[e]) < rank_p)) *out++ = ring[e];
    out = std::copy(in, in_last, out);
    // Every row is filled exactly: its size counted the ring and the incoming once each.
  }
  return adjacency;
}

double dot(const Vec3& a, const Vec3& b) {
  return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
}

/// The breadth-first growing over `adjacency`. `position` (null: the identity) maps an
/// input index to where the point is stored: the seeds are drawn in input indices, so the
/// segments are the same in any storage order. Labels are per stored point.
Segmentation grow_on(const IndexLists& adjacency, const std::vector<Vec3>& normals,
                     double cos_alpha, double cos_beta, std::uint64_t seed_value,
                     const Index* position) {
  const std::size_t n = normals.size();
  std::vector<Index> seeds = seed_order(n, seed_value);
  if (position)
    for (Index& s : seeds) s = position[s];

  Segmentation result;
  result.segment_of_point = detail::large_vector<Index>(n, kUnassigned);
  std::vector<Index> queue;  // breadth-first: every point's neighbours before theirs
  detail::reserve_large(queue, n);
  for (Index seed : seeds) {
    if (result.segment_of_point[seed] != kUnassigned) continue;
    const Index segment = Index(result.segment_size.size());
    // The reference normal is the seed's, fixed for the whole segment (Vanco's choice):
    // a reference that followed the growing front would let a segment drift around a
    // curved patch or a rounded edge, and beta could no longer stop it at a sharp one.
    const Vec3 reference = normals[seed];
    result.segment_of_point[seed] = segment;
    queue.clear();
    queue.push_back(seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Index p = queue[head];
      const Vec3 normal_p = normals[p];
      for (Index q : adjacency[p]) {
        if (result.segment_of_point[q] != kUnassigned) continue;
        // Normals are unoriented: compare |cos|. A rejected q stays free: another
        // point of this segment may still take it, else a later seed.
        if (std::abs(dot(normal_p, normals[q])) < cos_alpha) continue;
        if (std::abs(dot(normals[q], reference)) < cos_beta) continue;
        result.segment_of_point[q] = segment;
        queue.push_back(q);
      }
    }
    result.segment_size.push_back(Index(queue.size()));
  }
  return result;
}

}  // namespace

Segmentation grow_regions(const IndexLists& one_rings, const std::vector<Vec3>& normals,
                          const SegmentationParameters& parameters) {
  const std::size_t n = normals.size();
  if (one_rings.size() != n)
    throw InvalidInput("there are " + std::to_string(one_rings.size()) + " 1-rings but " +
                       std::to_string(n) + " normals");
  if (!detail::all_below(one_rings.items, n))
    for (Index q : one_rings.items)
      if (q >= n)
        throw InvalidInput("a 1-ring refers to point " + std::to_string(q) + " of a cloud of " +
                           std::to_string(n) + " points");
  // The input order is a storage order too: the identity.
  return detail::grow_regions_ranked(one_rings, normals, parameters, nullptr, nullptr);
}

Segmentation detail::grow_regions_ranked(const IndexLists& one_rings,
                                         const std::vector<Vec3>& normals,
                                         const SegmentationParameters& parameters,
                                         const Index* rank, const Index* position) {
  detail::check_threshold_angle(parameters.alpha_degrees, "alpha");
  detail::check_threshold_angle(parameters.beta_degrees, "beta");
  const double cos_alpha = std::cos(detail::radians(parameters.alpha_degrees));
  const double cos_beta = std::cos(detail::radians(parameters.beta_degrees));
  return grow_on(symmetric_adjacency(one_rings, rank), normals, cos_alpha, cos_beta,
                 parameters.seed, position);
}

}  // namespace featurelines
