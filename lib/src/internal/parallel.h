// Private to the library: when a per-point loop runs on several threads. Every parallel
// loop gives the result of its serial form bit for bit (results are gathered per block or
// per point, then taken in a fixed order), so the threshold changes the speed only.
#pragma once

#include <cstddef>
#include <cstdint>

namespace featurelines::detail {

/// Below this many points the cheap per-point loops run on one thread: a parallel region
/// costs more than it saves there (much more when the cores are shared).
constexpr std::int64_t kParallelMinimum = 50000;

/// The threshold in effect: kParallelMinimum unless a test has lowered it.
std::int64_t parallel_minimum();

/// For the tests only (not a parameter): sets the threshold, so that the 1-against-2-thread
/// determinism tests reach the parallel paths on small clouds. Not thread-safe against a
/// running pipeline; set it before, restore it after (ParallelMinimumForTests does both).
void set_parallel_minimum_for_tests(std::int64_t minimum);

/// Points per block where per-point results of a parallel loop are gathered per block and
/// then taken in block order (deterministic for any thread count and schedule): enough
/// blocks for a dynamic schedule to balance, few enough that their buffers cost nothing.
constexpr std::size_t kPointBlock = 16384;

/// Sets the threshold for its lifetime (tests).
class ParallelMinimumForTests {
 public:
  explicit ParallelMinimumForTests(std::int64_t minimum) : before_(parallel_minimum()) {
    set_parallel_minimum_for_tests(minimum);
  }
  ~ParallelMinimumForTests() { set_parallel_minimum_for_tests(before_); }
  ParallelMinimumForTests(const ParallelMinimumForTests&) = delete;
  ParallelMinimumForTests& operator=(const ParallelMinimumForTests&) = delete;

 private:
  std::int64_t before_;
};

}  // namespace featurelines::detail
