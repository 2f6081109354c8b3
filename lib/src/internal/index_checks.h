// Private to the library: entry checks on index arrays. The arrays of step 1 hold tens of
// millions of indices on big clouds, so the scan runs in parallel; a failure is then located
// serially, for the message.
#pragma once

#include "featurelines/errors.h"
#include "featurelines/types.h"

#include "internal/parallel.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace featurelines::detail {

/// True if every index is below `bound`.
inline bool all_below(const std::vector<Index>& indices, std::size_t bound) {
  const std::int64_t count = std::int64_t(indices.size());
  Index largest = 0;
#pragma omp parallel for schedule(static) reduction(max : largest) if (count > parallel_minimum())
  for (std::int64_t i = 0; i < count; ++i)
    largest = std::max(largest, indices[std::size_t(i)]);
  return count == 0 || std::size_t(largest) < bound;
}

/// An IndexLists is well formed for `list_count` lists with items below `item_bound`.
inline void check_index_lists(const IndexLists& lists, std::size_t list_count,
                              std::size_t item_bound, const char* what) {
  const std::string name(what);
  if (lists.offsets.size() != list_count + 1)
    throw InvalidInput(name + ": expected " + std::to_string(list_count) + " lists, got " +
                       std::to_string(lists.offsets.empty() ? 0 : lists.offsets.size() - 1));
  if (lists.offsets.front() != 0 || lists.offsets.back() != lists.items.size())
    throw InvalidInput(name + ": offsets do not span the items");
  for (std::size_t i = 0; i + 1 < lists.offsets.size(); ++i)
    if (lists.offsets[i] > lists.offsets[i + 1])
      throw InvalidInput(name + ": offsets decrease at list " + std::to_string(i));
  if (all_below(lists.items, item_bound)) return;
  for (Index item : lists.items)
    if (item >= item_bound)
      throw InvalidInput(name + ": index " + std::to_string(item) + " is out of range");
}

}  // namespace featurelines::detail
