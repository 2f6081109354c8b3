// Private to the library: Morton (Z-order) keys of grid cells and their stable radix
// sort, shared by the reordering of step 1 (spatial_order.h) and the k-NN grid.
#pragma once

#include "featurelines/types.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace featurelines::detail {

/// The low 21 bits of x, spread to every third bit.
inline std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffffull;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

/// The inverse of spread_bits: every third bit of x, from bit 0, compacted.
inline std::uint32_t compact_bits(std::uint64_t x) {
  x &= 0x1249249249249249ull;
  x = (x ^ (x >> 2)) & 0x10c30c30c30c30c3ull;
  x = (x ^ (x >> 4)) & 0x100f00f00f00f00full;
  x = (x ^ (x >> 8)) & 0x1f0000ff0000ffull;
  x = (x ^ (x >> 16)) & 0x1f00000000ffffull;
  x = (x ^ (x >> 32)) & 0x1fffffull;
  return std::uint32_t(x);
}

/// The Morton key of cell (x, y, z): their bits interleaved, x lowest.
inline std::uint64_t morton(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread_bits(x) | (spread_bits(y) << 1) | (spread_bits(z) << 2);
}

/// The Morton key of the grid cell holding p: per axis floor(to_cells(p[d] - lo[d])),
/// clamped to [0, top]. to_cells turns a coordinate offset into cells; each grid passes its
/// own (a product by cells per length, or a quotient by the cell edge), so the rounding is
/// the one its searches assume.
template <class ToCells>
std::uint64_t cell_key(const Vec3& p, const double lo[3], std::uint32_t top, ToCells&& to_cells) {
  std::uint32_t c[3];
  for (int d = 0; d < 3; ++d) {
    const double t = std::floor(to_cells(double(p[d]) - lo[d]));
    c[d] = t <= 0 ? 0u : t >= top ? top : std::uint32_t(t);
  }
  return morton(c[0], c[1], c[2]);
}

/// A key and the index it sorts.
struct KeyIndex {
  std::uint64_t key;
  Index index;
};

/// LSD radix sort by key, 11 bits a pass, only over the bits in use; stable, so equal keys
/// keep the index order and the layout is deterministic. On big arrays each thread counts
/// and scatters its own contiguous chunk, the chunks' places per digit in chunk order: the
/// same stable result for any thread count.
void radix_sort(std::vector<KeyIndex>& a, int bits);

/// The bounding cube of the points: its low corner and its edge (1 for a single point).
/// False when a coordinate is not finite.
bool bounding_cube(const std::vector<Vec3>& points, double lo[3], double& extent);

}  // namespace featurelines::detail
