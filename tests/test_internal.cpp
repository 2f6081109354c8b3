// The library's private layer (lib/src/internal/): the geometry helpers' documented values,
// splitmix64 against its reference output, the per-block gather (the same result for any
// thread count), the ring walk's order and its one-ring step, Morton keys, grid cells and
// the stable radix sort.
#include <catch2/catch.hpp>

#include "featurelines/types.h"
#include "internal/block_gather.h"
#include "internal/geometry.h"
#include "internal/morton.h"
#include "internal/parallel.h"
#include "internal/rings.h"
#include "internal/splitmix64.h"

#include <omp.h>

#include <cstdint>
#include <vector>

using namespace featurelines;

TEST_CASE("angle_between is in [0, pi] and kNoAngle for a zero vector") {
  CHECK(detail::angle_between(Vec3(1, 0, 0), Vec3(0, 2, 0)) == Approx(detail::kPi / 2));
  CHECK(detail::angle_between(Vec3(1, 0, 0), Vec3(-3, 0, 0)) == Approx(detail::kPi));
  CHECK(detail::angle_between(Vec3(1, 1, 0), Vec3(2, 2, 0)) == Approx(0.0).margin(1e-7));
  CHECK(detail::angle_between(Vec3(0, 0, 0), Vec3(1, 0, 0)) == detail::kNoAngle);
  CHECK(detail::angle_between(Vec3(1, 0, 0), Vec3(0, 0, 0)) == detail::kNoAngle);
  CHECK(detail::kNoAngle < 0);
  CHECK(detail::radians(180) == detail::kPi);
  CHECK(detail::radians(90) == Approx(detail::kPi / 2));
  CHECK(detail::distance(Vec3(1, 2, 3), Vec3(4, 6, 3)) == 5.0);
}

TEST_CASE("splitmix64 gives the reference implementation's output") {
  // Seed 0: the first outputs of Vigna's splitmix64.c.
  detail::SplitMix64 random(0);
  CHECK(random.next() == 0xE220A8397B1DCDAFull);
  CHECK(random.next() == 0x6E789E6AA1B965F4ull);
  CHECK(random.next() == 0x06C45D188009454Full);
  CHECK(detail::splitmix64_mix(detail::kSplitMixGamma) == 0xE220A8397B1DCDAFull);
  detail::SplitMix64 bounded(7);
  for (int i = 0; i < 1000; ++i) CHECK(bounded.below(3) < 3);
}

TEST_CASE("gather_per_block gives the serial result for any thread count") {
  const std::size_t n = 3 * detail::kPointBlock + 5;  // four blocks, the last one short
  const auto gather = [n] {
    std::vector<std::vector<Index>> blocks = detail::gather_per_block<Index>(
        n, [](std::size_t first, std::size_t last, std::vector<Index>& out) {
          for (std::size_t i = first; i < last; ++i)
            if (i % 7 == 0 || i + 1 == last) out.push_back(Index(i));
        });
    CHECK(blocks.size() == 4);
    return detail::concatenate(blocks);
  };
  std::vector<Index> expected;
  for (std::size_t i = 0; i < n; ++i)
    if (i % 7 == 0 || (i + 1) % detail::kPointBlock == 0 || i + 1 == n) expected.push_back(Index(i));
  CHECK(gather() == expected);  // below the threshold: serial
  const int threads_before = omp_get_max_threads();
  {
    const detail::ParallelMinimumForTests everything_parallel(0);
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      CHECK(gather() == expected);
    }
  }
  omp_set_num_threads(threads_before);
}

TEST_CASE("walk_rings visits ring by ring, each vertex once, in list order") {
  // 0 - 1 - 2 - 3 - 4 and a chord 1 - 3.
  const std::vector<std::vector<Index>> adjacency = {{1}, {0, 2, 3}, {1, 3}, {2, 1, 4}, {3}};
  const auto walk = [&](int rings) {
    std::vector<char> seen(adjacency.size(), 0);
    std::vector<Index> frontier{2}, next, visited;
    seen[2] = 1;
    detail::walk_rings(
        frontier, next, rings,
        [&](Index v) -> const std::vector<Index>& { return adjacency[v]; },
        [&](Index u) {
          if (seen[u]) return false;
          seen[u] = 1;
          return true;
        },
        [&](Index u) { visited.push_back(u); });
    return visited;
  };
  CHECK(walk(0).empty());
  CHECK(walk(1) == std::vector<Index>{1, 3});
  CHECK(walk(2) == std::vector<Index>{1, 3, 0, 4});
  CHECK(walk(5) == std::vector<Index>{1, 3, 0, 4});
}

TEST_CASE("next_ring gives each neighbour with the vertex it is reached from") {
  // The same path with its chord; from 2, joins(v, u) sees every (v, u) of the ring in
  // list order, the rejected ones too, and only the accepted u form the next ring.
  const std::vector<std::vector<Index>> adjacency = {{1}, {0, 2, 3}, {1, 3}, {2, 1, 4}, {3}};
  std::vector<Index> frontier{1, 3}, next;
  std::vector<Edge> offered;
  detail::next_ring(
      frontier, next, [&](Index v) -> const std::vector<Index>& { return adjacency[v]; },
      [&](Index v, Index u) {
        offered.emplace_back(v, u);
        return u == 0 || u == 4;
      });
  CHECK(offered == std::vector<Edge>{{1, 0}, {1, 2}, {1, 3}, {3, 2}, {3, 1}, {3, 4}});
  CHECK(frontier == std::vector<Index>{0, 4});
}

TEST_CASE("Morton keys interleave the bits; the radix sort is stable") {
  CHECK(detail::morton(1, 0, 0) == 1);
  CHECK(detail::morton(0, 1, 0) == 2);
  CHECK(detail::morton(0, 0, 1) == 4);
  CHECK(detail::morton(3, 0, 0) == 9);
  for (std::uint32_t x : {0u, 1u, 5u, 1234567u, (1u << 21) - 1}) {
    const std::uint64_t key = detail::morton(x, x / 3, x / 7);
    CHECK(detail::compact_bits(key) == x);
    CHECK(detail::compact_bits(key >> 1) == x / 3);
    CHECK(detail::compact_bits(key >> 2) == x / 7);
  }
  std::vector<detail::KeyIndex> keys;
  for (Index i = 0; i < 5000; ++i) keys.push_back({std::uint64_t((i * 7919u) % 13u), i});
  detail::radix_sort(keys, 4);
  for (std::size_t i = 1; i < keys.size(); ++i) {
    REQUIRE(keys[i - 1].key <= keys[i].key);
    if (keys[i - 1].key == keys[i].key) REQUIRE(keys[i - 1].index < keys[i].index);
  }
}

TEST_CASE("cell_key floors each axis to its cell and clamps to the grid") {
  const double lo[3] = {-1, 0, 2};
  const auto per_half = [](double x) { return x * 2; };  // cells of edge 0.5
  // (0.3, 1.74, 2.2): offsets 1.3, 1.74, 0.2 -> cells 2, 3, 0.
  CHECK(detail::cell_key(Vec3(0.3f, 1.74f, 2.2f), lo, 7, per_half) == detail::morton(2, 3, 0));
  // Below the low corner: cell 0; beyond the last cell: the last, 7.
  CHECK(detail::cell_key(Vec3(-5, 100, 2), lo, 7, per_half) == detail::morton(0, 7, 0));
  // A quotient gives the same cells where both are exact.
  CHECK(detail::cell_key(Vec3(0.3f, 1.74f, 2.2f), lo, 7, [](double x) { return x / 0.5; }) ==
        detail::morton(2, 3, 0));
}
