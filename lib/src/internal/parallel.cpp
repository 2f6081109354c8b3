#include "internal/parallel.h"

#include <atomic>

namespace featurelines::detail {
namespace {
std::atomic<std::int64_t> g_parallel_minimum{kParallelMinimum};
}  // namespace

std::int64_t parallel_minimum() { return g_parallel_minimum.load(std::memory_order_relaxed); }

void set_parallel_minimum_for_tests(std::int64_t minimum) {
  g_parallel_minimum.store(minimum < 0 ? 0 : minimum, std::memory_order_relaxed);
}

}  // namespace featurelines::detail
