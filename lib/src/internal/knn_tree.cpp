// nanoflann's KD-tree with an exact (distance, rank) order (see knn_tree.h).
#include "internal/knn_tree.h"

#include <nanoflann.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace featurelines::detail {
namespace {

/// nanoflann's duck-typed view of the points vector.
struct PointCloudAdaptor {
  const std::vector<Vec3>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const {
    return false;
  }
};

/// Squared Euclidean distance in double. The float differences are exact in double, so
/// two equal distances compare equal and the tie goes to the index, reproducibly.
struct SquaredDistance {
  using ElementType = float;
  using DistanceType = double;

  explicit SquaredDistance(const PointCloudAdaptor& cloud) : data(cloud) {}

  double evalMetric(const float* a, std::uint32_t b, std::size_t) const {
    const Vec3& q = data.points[b];
    const double dx = double(a[0]) - double(q[0]);
    const double dy = double(a[1]) - double(q[1]);
    const double dz = double(a[2]) - double(q[2]);
    return dx * dx + dy * dy + dz * dz;
  }
  template <class U, class V>
  double accum_dist(U a, V b, std::size_t) const {
    const double d = double(a) - double(b);
    return d * d;
  }

  const PointCloudAdaptor& data;
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<SquaredDistance, PointCloudAdaptor, 3,
                                                   std::uint32_t>;

/// A nanoflann result set keeping the `capacity` smallest (distance, index) pairs, the
/// query point itself left out (by index, so its duplicates are kept as neighbours).
class NearestByDistanceThenIndex {
 public:
  /// `bound`: a squared distance within which at least `capacity` points other than
  /// `self` are known to lie; it prunes the search from the start.
  NearestByDistanceThenIndex(Index self, std::size_t capacity, Index* indices,
                             double* distances, double bound, const Index* rank)
      : self_(self), capacity_(capacity), indices_(indices), distances_(distances),
        bound_(inflated(bound)), rank_(rank) {}

  bool addPoint(double distance, std::uint32_t index) {
    if (index == self_) return true;
    if (count_ == capacity_ &&
        !before(distance, index, distances_[capacity_ - 1], indices_[capacity_ - 1]))
      return true;
    std::size_t slot = count_ < capacity_ ? count_++ : capacity_ - 1;
    while (slot > 0 && before(distance, index, distances_[slot - 1], indices_[slot - 1])) {
      distances_[slot] = distances_[slot - 1];
      indices_[slot] = indices_[slot - 1];
      --slot;
    }
    distances_[slot] = distance;
    indices_[slot] = index;
    return true;
  }

  /// nanoflann offers a leaf point only when its distance is strictly below this, and
  /// prunes a cell when its lower bound is above it. Inflated a little so that points at
  /// exactly the current worst distance (ties) still reach addPoint, which decides by
  /// index; the margin also covers rounding in the tree's incremental cell bounds.
  double worstDist() const {
    return count_ < capacity_ ? bound_ : inflated(distances_[capacity_ - 1]);
  }
  bool full() const { return count_ == capacity_; }
  std::size_t size() const { return count_; }

 private:
  static double inflated(double squared_distance) {
    return squared_distance * (1.0 + 1e-9) + std::numeric_limits<double>::min();
  }
  bool before(double d, Index i, double other_d, Index other_i) const {
    return d < other_d ||
           (d == other_d && (rank_ ? rank_[i] < rank_[other_i] : i < other_i));
  }

  Index self_;
  std::size_t capacity_;
  std::size_t count_ = 0;
  Index* indices_;
  double* distances_;
  double bound_;
  const Index* rank_;
};

}  // namespace

void tree_neighbors(const std::vector<Vec3>& points, std::size_t kk,
                    const std::vector<Index>* queries, const Index* rank, Index* items,
                    bool compact) {
  const PointCloudAdaptor adaptor{points};
  // Leaf size 16: for k around 15 a little faster than nanoflann's default 10.
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const std::int64_t count = std::int64_t(queries ? queries->size() : points.size());
#pragma omp parallel
  {
    // One scratch buffer per thread, none per point.
    std::vector<double> distances(kk);
    const Vec3* previous = nullptr;  // this thread's previous query
    double previous_kth = 0;         // and the distance of its k-th neighbour
    // Queries in the tree's leaf order, not the index order: consecutive queries then
    // walk the same leaves, which stay in cache. Each point writes only its own slots.
#pragma omp for schedule(static)
    for (std::int64_t position = 0; position < count; ++position) {
      const std::size_t i = queries ? (*queries)[std::size_t(position)]
                                    : tree.vAcc[std::size_t(position)];
      // The previous query's k neighbours and itself lie within d_k(prev) + |p - prev| of
      // p: at least k points besides p. That bound prunes from the first leaf on; it
      // changes the work, never the answer.
      double bound = std::numeric_limits<double>::max();
      if (previous != nullptr) {
        const double r = std::sqrt(previous_kth) +
                         std::sqrt(SquaredDistance(adaptor).evalMetric(
                             points[i].data(), std::uint32_t(previous - points.data()), 3));
        bound = r * r;
      }
      const std::size_t slot = queries && compact ? std::size_t(position) : i;
      NearestByDistanceThenIndex found(Index(i), kk, items + slot * kk, distances.data(), bound,
                                       rank);
      tree.findNeighbors(found, points[i].data(), nanoflann::SearchParams());
      previous = &points[i];
      previous_kth = distances[kk - 1];
    }
  }
}

}  // namespace featurelines::detail
