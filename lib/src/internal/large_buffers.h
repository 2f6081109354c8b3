// Private to the library: the per-point arrays of step 1 (tens of megabytes on a million
// points) on transparent huge pages. The kernel here gives 2 MiB pages only to memory
// that asks for them (THP mode "madvise", Debian's default). On bench/run_speed.sh's 1M
// cloud, /usr/bin/time: 75,000 page faults and 2.00 s with 4 KiB pages only, 11,000 and
// 1.47 s with this advice, the same output.
#pragma once

#include <cstddef>
#include <iterator>
#include <vector>

namespace featurelines::detail {

/// Asks for 2 MiB pages on the whole 2 MiB blocks inside [data, data + bytes), before
/// they are first touched. A hint: without THP (or not on Linux) nothing changes.
void advise_huge_pages(void* data, std::size_t bytes);

/// Gives v room for n elements, in memory advised for huge pages when the block is big
/// (from 4 MiB on); the elements v holds are kept.
template <class T>
void reserve_large(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  std::vector<T> fresh;
  fresh.reserve(n);
  advise_huge_pages(fresh.data(), n * sizeof(T));
  fresh.insert(fresh.end(), std::make_move_iterator(v.begin()),
               std::make_move_iterator(v.end()));
  v.swap(fresh);
}

/// A vector of n copies of value, allocated as reserve_large does.
template <class T>
std::vector<T> large_vector(std::size_t n, const T& value = T()) {
  std::vector<T> v;
  reserve_large(v, n);
  v.assign(n, value);
  return v;
}

}  // namespace featurelines::detail
