// Private to the library (the tests use it too): splitmix64 (Steele, Lea, Flood 2014),
// tiny, fast and specified bit for bit, so random choices are the same on every platform.
#pragma once

#include <cstdint>

namespace featurelines::detail {

/// splitmix64's increment (2^64 / golden ratio, odd).
constexpr std::uint64_t kSplitMixGamma = 0x9E3779B97F4A7C15ull;

/// splitmix64's output function: a bijective mix of all 64 bits (also a good hash).
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// The generator: a 64-bit state advanced by the gamma, each output mixed.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() { return splitmix64_mix(state_ += kSplitMixGamma); }
  /// Uniform in [0, range), unbiased (Lemire's multiply-and-reject).
  std::uint64_t below(std::uint64_t range) {
    __extension__ typedef unsigned __int128 Wide;  // GCC and Clang; __extension__: -Wpedantic
    Wide m = static_cast<Wide>(next()) * range;
    std::uint64_t low = static_cast<std::uint64_t>(m);
    if (low < range) {
      const std::uint64_t threshold = (0 - range) % range;
      while (low < threshold) {
        m = static_cast<Wide>(next()) * range;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

 private:
  std::uint64_t state_;
};

}  // namespace featurelines::detail
