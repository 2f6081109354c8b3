// Morton keys and their radix sort (see morton.h); the Morton order of step 1.
#include "internal/morton.h"

#include "internal/large_buffers.h"
#include "internal/parallel.h"
#include "internal/spatial_order.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace featurelines {

namespace detail {

/// LSD radix sort by key, 11 bits a pass, only over the bits in use; stable, so equal keys
/// keep the index order and the layout is deterministic. On big arrays each thread counts
/// and scatters its own contiguous chunk, the chunks' places per digit in chunk order: the
/// same stable result for any thread count.
void radix_sort(std::vector<KeyIndex>& a, int bits) {
  const std::size_t n = a.size();
  std::vector<KeyIndex> b = detail::large_vector<KeyIndex>(n);
  constexpr int kDigit = 11;
  constexpr std::size_t kBuckets = std::size_t(1) << kDigit;
  const bool parallel = std::int64_t(n) > detail::parallel_minimum();
  const std::size_t chunks = parallel ? std::size_t(std::max(1, omp_get_max_threads())) : 1;
  std::vector<std::size_t> count(chunks * kBuckets);  // [chunk][digit]
  for (int shift = 0; shift < bits; shift += kDigit) {
    const auto digit = [shift](const KeyIndex& e) {
      return std::size_t((e.key >> shift) & (kBuckets - 1));
    };
#pragma omp parallel if (parallel)
    {
#pragma omp for schedule(static)
      for (std::int64_t c = 0; c < std::int64_t(chunks); ++c) {
        std::size_t* mine = count.data() + std::size_t(c) * kBuckets;
        std::fill(mine, mine + kBuckets, 0);
        for (std::size_t i = n * std::size_t(c) / chunks, last = n * std::size_t(c + 1) / chunks;
             i < last; ++i)
          ++mine[digit(a[i])];
      }
#pragma omp single
      {
        std::size_t sum = 0;
        for (std::size_t d = 0; d < kBuckets; ++d)
          for (std::size_t t = 0; t < chunks; ++t) {
            const std::size_t here = count[t * kBuckets + d];
            count[t * kBuckets + d] = sum;
            sum += here;
          }
      }
#pragma omp for schedule(static)
      for (std::int64_t c = 0; c < std::int64_t(chunks); ++c) {
        std::size_t* mine = count.data() + std::size_t(c) * kBuckets;
        for (std::size_t i = n * std::size_t(c) / chunks, last = n * std::size_t(c + 1) / chunks;
             i < last; ++i)
          b[mine[digit(a[i])]++] = a[i];
      }
    }
    a.swap(b);
  }
}

/// The bounding cube of the points: its low corner and its edge (1 for a single point).
/// False when a coordinate is not finite.
bool bounding_cube(const std::vector<Vec3>& points, double lo[3], double& extent) {
  double hi[3];
  for (int d = 0; d < 3; ++d) lo[d] = hi[d] = points[0][d];
  for (const Vec3& p : points)
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(p[d])) return false;
      lo[d] = std::min(lo[d], double(p[d]));
      hi[d] = std::max(hi[d], double(p[d]));
    }
  extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(extent > 0)) extent = 1;
  return true;
}

}  // namespace detail

std::vector<Index> detail::morton_order(const std::vector<Vec3>& points) {
  const std::size_t n = points.size();
  if (n == 0) return {};
  double lo[3], extent = 1;
  if (!bounding_cube(points, lo, extent)) return {};
  // 10 bits per axis (three radix passes): the order only has to keep neighbours close
  // in memory; the results never depend on it (ties go by input index).
  constexpr int kOrderBits = 10;
  const double scale = double(1u << kOrderBits) / extent;
  const std::uint32_t top = (1u << kOrderBits) - 1;
  std::vector<KeyIndex> keys = detail::large_vector<KeyIndex>(n);
  const std::int64_t count = std::int64_t(n);
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
  for (std::int64_t i = 0; i < count; ++i)
    keys[std::size_t(i)] = {
        cell_key(points[std::size_t(i)], lo, top, [scale](double x) { return x * scale; }),
        Index(i)};
  radix_sort(keys, 3 * kOrderBits);
  std::vector<Index> order = detail::large_vector<Index>(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = keys[i].index;
  return order;
}

}  // namespace featurelines
