// Private to the library: the deterministic gather of a parallel per-point loop. The
// points are cut into blocks of consecutive indices; threads take one block at a time
// (dynamic: their costs differ) and append to the block's own buffer; the buffers are then
// read in block order. So the result is the same for any thread count and schedule, and no
// per-point scratch array is needed.
#pragma once

#include "internal/parallel.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace featurelines::detail {

/// Blocks of kPointBlock points covering n points.
inline std::size_t point_blocks(std::size_t n) { return (n + kPointBlock - 1) / kPointBlock; }

/// Calls body(first, last, out) for every block [first, last) of the n points, in parallel
/// above parallel_minimum() points, `out` being that block's own buffer (initially
/// empty); returns the buffers in block order. Per-thread scratch goes in `make_scratch()`,
/// made once per thread and passed as body's fourth argument.
template <class T, class MakeScratch, class Body>
std::vector<std::vector<T>> gather_per_block(std::size_t n, MakeScratch make_scratch,
                                             Body body) {
  const std::size_t blocks = point_blocks(n);
  std::vector<std::vector<T>> out(blocks);
#pragma omp parallel if (std::int64_t(n) > parallel_minimum())
  {
    auto scratch = make_scratch();
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t b = 0; b < std::int64_t(blocks); ++b) {
      const std::size_t first = std::size_t(b) * kPointBlock;
      body(first, std::min(n, first + kPointBlock), out[std::size_t(b)], scratch);
    }
  }
  return out;
}

/// gather_per_block without scratch: body(first, last, out).
template <class T, class Body>
std::vector<std::vector<T>> gather_per_block(std::size_t n, Body body) {
  return gather_per_block<T>(
      n, [] { return 0; },
      [&body](std::size_t first, std::size_t last, std::vector<T>& out, int) {
        body(first, last, out);
      });
}

/// The buffers of gather_per_block one after the other, each released once copied.
template <class T>
std::vector<T> concatenate(std::vector<std::vector<T>>& blocks) {
  std::vector<T> all;
  for (std::vector<T>& block : blocks) {
    all.insert(all.end(), block.begin(), block.end());
    std::vector<T>().swap(block);
  }
  return all;
}

}  // namespace featurelines::detail
