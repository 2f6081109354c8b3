// The uniform grid of step 1's k-NN search (see knn_grid.h).
#include "internal/knn_grid.h"

#include "internal/large_buffers.h"
#include "internal/morton.h"
#include "internal/parallel.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace featurelines::detail {
namespace {

// ---- The grid ------------------------------------------------------------------------
//
// Cells are the cubes of an octree over the bounding cube, at one level chosen for the
// density; they are found by a hash of their Morton key, and the points are copied in
// Morton order, so a cell and its neighbours are contiguous runs. The queries of one cell
// share the candidates of its 3x3x3 block; a query is settled when its k-th distance is
// below the distance to the block's boundary (then no point outside can be nearer), else
// the block grows by rings. The answer is the same exact (distance, index) order as the
// tree's: only the candidate set differs, never the comparison.

constexpr int kBits = 21;  ///< Morton bits per axis at the finest level
/// Mean number of points per occupied cell the cell size is chosen for.
constexpr double kTargetOccupancy = 6.0;
/// Rings beyond the 3x3x3 block tried before a query goes to the tree.
constexpr int kMaxRing = 4;
/// Cells the ball of the k-th distance may span before a query goes to the tree.
constexpr std::int64_t kMaxBallCells = 1000;

struct GridPoint {
  float x, y, z;
  Index id;  ///< index in the input
};

/// Candidate points, one array per coordinate (the float pass vectorises). The arrays
/// only grow: clearing keeps their memory, appending writes without a size check per
/// point.
class Candidates {
 public:
  void clear() { size_ = 0; }
  void append(const GridPoint* first, const GridPoint* last) {
    const std::size_t m = std::size_t(last - first);
    if (size_ + m > id_.size()) {
      const std::size_t capacity = std::max<std::size_t>(2 * id_.size(), size_ + m);
      x_.resize(capacity);
      y_.resize(capacity);
      z_.resize(capacity);
      id_.resize(capacity);
    }
    for (std::size_t j = 0; j < m; ++j) {
      x_[size_ + j] = first[j].x;
      y_[size_ + j] = first[j].y;
      z_[size_ + j] = first[j].z;
      id_[size_ + j] = first[j].id;
    }
    size_ += m;
  }
  std::size_t size() const { return size_; }
  const float* x() const { return x_.data(); }
  const float* y() const { return y_.data(); }
  const float* z() const { return z_.data(); }
  const Index* id() const { return id_.data(); }

 private:
  std::size_t size_ = 0;
  std::vector<float> x_, y_, z_;
  std::vector<Index> id_;
};

/// Per-thread buffers of the float pre-filter: distances, and the candidates passing.
struct FilterScratch {
  std::vector<float> f;
  std::vector<std::uint32_t> pass;
};

/// The k nearest so far of one query, sorted by (distance, index); the same order as the
/// tree's (knn_tree.cpp).
class TopK {
 public:
  /// `bound`: a squared distance within which at least k points other than `self` are
  /// known to lie (inflated by the caller); farther points are refused from the start.
  TopK(std::size_t k, Index self, double bound, const Index* rank)
      : k_(k), self_(self), rank_(rank) {
    set_limit(bound);
  }
  void offer(double d, Index id) {
    if (id == self_) return;
    if (count_ < k_) {
      if (d > limit_) return;
    } else if (!before(d, id, distance_[k_ - 1], index_[k_ - 1])) {
      return;
    }
    // Insertion in (distance, rank) order: first past the farther ones, then past the
    // equally far ones of higher rank (ties are rare, so the main loop tests d only).
    std::size_t slot = count_ < k_ ? count_++ : k_ - 1;
    while (slot > 0 && distance_[slot - 1] > d) {
      distance_[slot] = distance_[slot - 1];
      index_[slot] = index_[slot - 1];
      --slot;
    }
    while (slot > 0 && distance_[slot - 1] == d && rank_of(id) < rank_of(index_[slot - 1])) {
      distance_[slot] = distance_[slot - 1];
      index_[slot] = index_[slot - 1];
      --slot;
    }
    distance_[slot] = d;
    index_[slot] = id;
    if (count_ == k_) set_limit(distance_[k_ - 1]);
  }
  /// Offers every candidate; a cheap float distance first rejects those that cannot
  /// enter (float rounding is below 1e-6 relative, far inside the 1e-5 slack), so the
  /// exact double comparison decides exactly as if every candidate were offered.
  void offer_all(const Candidates& c, const double q[3], FilterScratch& scratch) {
    const std::size_t m = c.size();
    if (scratch.f.size() < m + 1) {
      scratch.f.resize(std::max(m + 1, 2 * scratch.f.size()));
      scratch.pass.resize(scratch.f.size());
    }
    const float qx = float(q[0]), qy = float(q[1]), qz = float(q[2]);
    float* f = scratch.f.data();
    const float* x = c.x();
    const float* y = c.y();
    const float* z = c.z();
#pragma omp simd
    for (std::size_t j = 0; j < m; ++j) {
      const float dx = qx - x[j], dy = qy - y[j], dz = qz - z[j];
      f[j] = dx * dx + dy * dy + dz * dz;
    }
    // The candidates under the current limit, listed without a branch per candidate
    // (which ones pass is unpredictable); the limit only falls, offer decides exactly.
    std::uint32_t* pass = scratch.pass.data();
    std::size_t passed = 0;
    const float limit = float_limit_;
    for (std::size_t j = 0; j < m; ++j) {
      pass[passed] = std::uint32_t(j);
      passed += f[j] <= limit;
    }
    for (std::size_t t = 0; t < passed; ++t) {
      const std::size_t j = pass[t];
      if (f[j] > float_limit_) continue;
      const double dx = q[0] - double(x[j]), dy = q[1] - double(y[j]), dz = q[2] - double(z[j]);
      offer(dx * dx + dy * dy + dz * dz, c.id()[j]);
    }
  }
  bool full() const { return count_ == k_; }

  double worst() const { return distance_[k_ - 1]; }
  const Index* indices() const { return index_; }

  static constexpr std::size_t kCapacity = KnnGrid::kMaxK;

 private:
  Index rank_of(Index i) const { return rank_ ? rank_[i] : i; }
  bool before(double d, Index i, double other_d, Index other_i) const {
    return d < other_d || (d == other_d && rank_of(i) < rank_of(other_i));
  }
  /// The float pre-filter passes every candidate whose float distance f has
  /// f * (1 - 1e-5) <= limit: its bound is limit / (1 - 1e-5), made a float rounded up
  /// (the 1e-6 margin exceeds float rounding, 6e-8 relative).
  void set_limit(double limit) {
    limit_ = limit;
    float_limit_ = float(limit / (1 - 1e-5) * (1 + 1e-6));
  }
  std::size_t k_;
  Index self_;
  std::size_t count_ = 0;
  double limit_ = 0;  ///< the bound until k are found, then the k-th distance
  float float_limit_ = 0;  ///< see set_limit
  const Index* rank_;
  double distance_[kCapacity];
  Index index_[kCapacity];
};

}  // namespace

class Grid {
 public:
  /// False when the grid cannot be used (a non-finite coordinate): the tree does it all.
  bool build(const std::vector<Vec3>& points) {
    const std::size_t n = points.size();
    if (!bounding_cube(points, lo_, extent_)) return false;
    cell_size_ = choose_cell_size(points);
    cells_per_axis_ = std::min<std::int64_t>(std::int64_t(1) << kBits,
                                             std::int64_t(extent_ / cell_size_) + 1);
    int bits = 1;
    while ((std::int64_t(1) << bits) < cells_per_axis_) ++bits;
    const std::uint32_t top = std::uint32_t(cells_per_axis_ - 1);

    std::vector<KeyIndex> keys = detail::large_vector<KeyIndex>(n);
    const std::int64_t count = std::int64_t(n);
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
    for (std::int64_t i = 0; i < count; ++i)
      keys[std::size_t(i)] = {
          cell_key(points[std::size_t(i)], lo_, top, [this](double x) { return x / cell_size_; }),
          Index(i)};
    radix_sort(keys, 3 * bits);

    // Cells, their point runs, the points in that order, the hash.
    detail::reserve_large(sorted_, n);
    sorted_.resize(n);
    cell_first_.clear();
    cell_key_.clear();
#pragma omp parallel for schedule(static) if (count > detail::parallel_minimum())
    for (std::int64_t i = 0; i < count; ++i) {
      const Vec3& p = points[keys[std::size_t(i)].index];
      sorted_[std::size_t(i)] = {p[0], p[1], p[2], keys[std::size_t(i)].index};
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t key = keys[i].key;
      if (i == 0 || key != cell_key_.back()) {
        cell_key_.push_back(key);
        cell_first_.push_back(Index(i));
      }
    }
    cell_first_.push_back(Index(n));
    std::size_t table = 16;
    while (table < 2 * cell_key_.size()) table *= 2;
    hash_bits_ = 0;
    while ((std::size_t(1) << hash_bits_) < table) ++hash_bits_;
    hash_.assign(table, kEmpty);
    for (std::size_t c = 0; c < cell_key_.size(); ++c) {
      std::size_t h = slot(cell_key_[c]);
      while (hash_[h] != kEmpty) h = (h + 1) & (table - 1);
      hash_[h] = Index(c);
    }
    return true;
  }

  /// The cell edge for a mean of kTargetOccupancy points per occupied cell. Estimated on
  /// a subsample by counting the occupied cubes of each octree level, and interpolated
  /// between levels with the growth rate measured there (4 per level on a surface).
  double choose_cell_size(const std::vector<Vec3>& points) const {
    const std::size_t n = points.size();
    const std::size_t stride = std::max<std::size_t>(1, n / 65536);
    const double scale = double(1u << kBits) / extent_;
    const std::uint32_t top = (1u << kBits) - 1;
    std::vector<std::uint64_t> keys;
    keys.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride)
      keys.push_back(cell_key(points[i], lo_, top, [scale](double x) { return x * scale; }));
    std::sort(keys.begin(), keys.end());
    std::array<double, kBits + 1> cells{};
    for (int level = 0; level <= kBits; ++level) cells[std::size_t(level)] = 1;
    for (std::size_t i = 1; i < keys.size(); ++i) {
      const std::uint64_t diff = keys[i] ^ keys[i - 1];
      if (diff == 0) continue;
      const int highest = 63 - __builtin_clzll(diff);
      for (int level = std::max(0, kBits - highest / 3); level <= kBits; ++level)
        ++cells[std::size_t(level)];
    }
    // The finest level where the subsample still has >= 4 points per cell: there the
    // count of occupied cells is reliable.
    const double sample = double(keys.size());
    int level = 0;
    for (int l = 1; l <= kBits; ++l)
      if (sample / cells[std::size_t(l)] >= 4) level = l;
    const double mean = double(n) / cells[std::size_t(level)];  // points per cell, all points
    double growth = 4;
    if (level > 0) growth = std::min(8.0, std::max(2.0, cells[std::size_t(level)] /
                                                          cells[std::size_t(level - 1)]));
    const double exponent = std::log2(growth);
    double h = extent_ / double(1u << level) * std::pow(kTargetOccupancy / mean, 1 / exponent);
    return std::max(h, extent_ / double(top));
  }

  std::size_t cell_count() const { return cell_key_.size(); }

  /// The groups of more than `limit` exactly equal points, each as its input indices in
  /// rank order; groups in order of their lowest rank. Equal points share a cell, so only
  /// cells of more than `limit` points are looked at: on ordinary clouds few or none.
  std::vector<std::vector<Index>> duplicate_groups(std::size_t limit, const Index* rank) const {
    const auto rank_of = [rank](Index i) { return rank ? rank[i] : i; };
    std::vector<std::vector<Index>> groups;
    std::vector<GridPoint> cell;
    for (std::size_t c = 0; c < cell_key_.size(); ++c) {
      if (cell_first_[c + 1] - cell_first_[c] <= limit) continue;
      cell.assign(sorted_.begin() + cell_first_[c], sorted_.begin() + cell_first_[c + 1]);
      const auto less = [](const GridPoint& a, const GridPoint& b) {
        if (a.x != b.x) return a.x < b.x;
        if (a.y != b.y) return a.y < b.y;
        return a.z < b.z;
      };
      std::sort(cell.begin(), cell.end(), less);
      for (std::size_t first = 0, last; first < cell.size(); first = last) {
        last = first + 1;
        while (last < cell.size() && !less(cell[first], cell[last])) ++last;
        if (last - first <= limit) continue;
        std::vector<Index> group;
        group.reserve(last - first);
        for (std::size_t j = first; j < last; ++j) group.push_back(cell[j].id);
        std::sort(group.begin(), group.end(),
                  [&](Index a, Index b) { return rank_of(a) < rank_of(b); });
        groups.push_back(std::move(group));
      }
    }
    std::sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
      return rank_of(a[0]) < rank_of(b[0]);
    });
    return groups;
  }

  /// The k nearest of every point of cell c, into out (k per input index). Queries the
  /// grid cannot settle are appended to `unsettled`.
  /// The last settled query of a thread and its k-th distance.
  struct Previous {
    bool valid = false;
    double q[3] = {0, 0, 0};
    double kth = 0;
  };

  void query_cell(std::size_t c, std::size_t k, const Index* rank, Index* out,
                  Candidates& candidates, std::vector<Index>& unsettled,
                  Previous& previous) const {
    std::int64_t cc[3];
    cell_coordinates(cell_key_[c], cc);
    candidates.clear();
    // The cell itself first: its points are the nearest, the k-th distance drops soon.
    append_cell(c, candidates);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx != 0 || dy != 0 || dz != 0) append_cell(cc, dx, dy, dz, candidates);

    for (Index s = cell_first_[c]; s < cell_first_[c + 1]; ++s) {
      const GridPoint& p = sorted_[s];
      const double q[3] = {p.x, p.y, p.z};
      // The previous query's k neighbours and itself lie within d_k(prev) + |p - prev|
      // of p: at least k points besides p. That bound prunes from the first candidate
      // on; it changes the work, never the answer.
      double bound = std::numeric_limits<double>::infinity();
      if (previous.valid) {
        const double dx = q[0] - previous.q[0], dy = q[1] - previous.q[1],
                     dz = q[2] - previous.q[2];
        const double r = std::sqrt(previous.kth) + std::sqrt(dx * dx + dy * dy + dz * dz);
        bound = r * r * (1 + 1e-9) + 1e-300;
      }
      TopK top(k, p.id, bound, rank);
      top.offer_all(candidates, q, filter_scratch());
      // Rings until k are found (a sparse spot), then the ball of the k-th distance.
      int ring = 1;
      while (!top.full() && ring <= kMaxRing) {
        ++ring;
        Candidates& shell = shell_buffer();
        shell.clear();
        for (int dz = -ring; dz <= ring; ++dz)
          for (int dy = -ring; dy <= ring; ++dy)
            for (int dx = -ring; dx <= ring; ++dx)
              if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) == ring)
                append_cell(cc, dx, dy, dz, shell);
        top.offer_all(shell, q, filter_scratch());
      }
      const bool settled = top.full() && (top.worst() < squared_margin(q, cc, ring) ||
                                          search_ball(q, cc, ring, top));
      if (!settled) {
        unsettled.push_back(p.id);
        continue;
      }
      std::copy(top.indices(), top.indices() + k, out + std::size_t(p.id) * k);
      previous = {true, {q[0], q[1], q[2]}, top.worst()};
    }
  }

 private:
  static constexpr Index kEmpty = std::numeric_limits<Index>::max();

  std::size_t slot(std::uint64_t key) const {
    return std::size_t((key * 0x9E3779B97F4A7C15ull) >> (64 - hash_bits_));
  }
  std::int64_t find(std::uint64_t key) const {
    const std::size_t mask = hash_.size() - 1;
    for (std::size_t h = slot(key);; h = (h + 1) & mask) {
      const Index c = hash_[h];
      if (c == kEmpty) return -1;
      if (cell_key_[c] == key) return c;
    }
  }
  void cell_coordinates(std::uint64_t key, std::int64_t cc[3]) const {
    cc[0] = compact_bits(key);
    cc[1] = compact_bits(key >> 1);
    cc[2] = compact_bits(key >> 2);
  }
  void append_cell(std::size_t c, Candidates& out) const {
    out.append(sorted_.data() + cell_first_[c], sorted_.data() + cell_first_[c + 1]);
  }
  void append_cell(const std::int64_t cc[3], int dx, int dy, int dz,
                   Candidates& out) const {
    const std::int64_t x = cc[0] + dx, y = cc[1] + dy, z = cc[2] + dz;
    if (x < 0 || y < 0 || z < 0 || x >= cells_per_axis_ || y >= cells_per_axis_ ||
        z >= cells_per_axis_)
      return;
    const std::int64_t c =
        find(morton(std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)));
    if (c >= 0) append_cell(std::size_t(c), out);
  }
  /// Offers the points of every cell outside the block (cells within `ring` of cc,
  /// already offered) that meets the ball of the current k-th distance around q. False,
  /// having offered nothing, when that ball spans too many cells (the tree does it).
  bool search_ball(const double q[3], const std::int64_t cc[3], int ring, TopK& top) const {
    const double slack = 1e-9 * extent_;
    const double radius = std::sqrt(top.worst()) * (1 + 1e-9) + slack;
    std::int64_t first[3], last[3];
    std::int64_t cells = 1;
    for (int d = 0; d < 3; ++d) {
      first[d] = std::max<std::int64_t>(
          0, std::int64_t(std::floor((q[d] - radius - lo_[d]) / cell_size_)));
      last[d] = std::min<std::int64_t>(
          cells_per_axis_ - 1, std::int64_t(std::floor((q[d] + radius - lo_[d]) / cell_size_)));
      cells *= std::max<std::int64_t>(0, last[d] - first[d] + 1);
    }
    if (cells > kMaxBallCells) return false;
    Candidates& shell = shell_buffer();
    for (std::int64_t z = first[2]; z <= last[2]; ++z)
      for (std::int64_t y = first[1]; y <= last[1]; ++y)
        for (std::int64_t x = first[0]; x <= last[0]; ++x) {
          const std::int64_t c[3] = {x, y, z};
          if (std::abs(x - cc[0]) <= ring && std::abs(y - cc[1]) <= ring &&
              std::abs(z - cc[2]) <= ring)
            continue;
          double gap2 = 0;
          for (int d = 0; d < 3; ++d) {
            const double below = lo_[d] + double(c[d]) * cell_size_ - q[d];
            const double above = q[d] - (lo_[d] + double(c[d] + 1) * cell_size_);
            const double gap = std::max(0.0, std::max(below, above) - slack);
            gap2 += gap * gap;
          }
          const double r = std::sqrt(top.worst()) * (1 + 1e-9) + slack;
          if (gap2 > r * r) continue;
          const std::int64_t cell =
              find(morton(std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)));
          if (cell < 0) continue;
          shell.clear();
          append_cell(std::size_t(cell), shell);
          top.offer_all(shell, q, filter_scratch());
        }
    return true;
  }
  /// The squared distance from q to the outside of the block of cells within `ring` of
  /// cell cc, less a margin for the rounding of the cell coordinates. A side of the block
  /// at the border of the grid does not count: no point lies beyond it.
  double squared_margin(const double q[3], const std::int64_t cc[3], int ring) const {
    double margin = std::numeric_limits<double>::infinity();
    for (int d = 0; d < 3; ++d) {
      if (cc[d] - ring > 0)
        margin = std::min(margin, q[d] - (lo_[d] + double(cc[d] - ring) * cell_size_));
      if (cc[d] + ring + 1 < cells_per_axis_)
        margin = std::min(margin, lo_[d] + double(cc[d] + ring + 1) * cell_size_ - q[d]);
    }
    margin -= 1e-9 * extent_;
    return margin > 0 ? margin * margin : 0.0;
  }
  static Candidates& shell_buffer() {
    thread_local Candidates buffer;
    return buffer;
  }
  static FilterScratch& filter_scratch() {
    thread_local FilterScratch buffer;
    return buffer;
  }

  double lo_[3] = {0, 0, 0};
  double extent_ = 1;
  double cell_size_ = 1;
  std::int64_t cells_per_axis_ = 1;
  int hash_bits_ = 4;
  std::vector<GridPoint> sorted_;
  std::vector<Index> cell_first_;
  std::vector<std::uint64_t> cell_key_;
  std::vector<Index> hash_;
};

KnnGrid::KnnGrid() : grid_(std::make_unique<Grid>()) {}
KnnGrid::~KnnGrid() = default;

bool KnnGrid::build(const std::vector<Vec3>& points) { return grid_->build(points); }

std::vector<std::vector<Index>> KnnGrid::duplicate_groups(std::size_t limit,
                                                          const Index* rank) const {
  return grid_->duplicate_groups(limit, rank);
}

std::vector<Index> KnnGrid::query_all(std::size_t kk, const Index* rank, Index* items) const {
  // Cells in parallel (dynamic: their sizes differ); each query writes only its own k
  // slots, so the result does not depend on the schedule. The few unsettled queries are
  // gathered and sorted, for the tree.
  const std::int64_t cells = std::int64_t(grid_->cell_count());
  std::vector<std::vector<Index>> unsettled_of_thread;
#pragma omp parallel
  {
#pragma omp single
    unsettled_of_thread.resize(std::size_t(omp_get_num_threads()));
    Candidates candidates;
    Grid::Previous previous;
    std::vector<Index>& unsettled = unsettled_of_thread[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t c = 0; c < cells; ++c)
      grid_->query_cell(std::size_t(c), kk, rank, items, candidates, unsettled, previous);
  }
  std::vector<Index> unsettled;
  for (const auto& u : unsettled_of_thread) unsettled.insert(unsettled.end(), u.begin(), u.end());
  std::sort(unsettled.begin(), unsettled.end());
  return unsettled;
}

}  // namespace featurelines::detail
