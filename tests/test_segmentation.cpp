// Tests of step 1, the first-order segmentation (section 2.2): kNN, 1-ring, normals,
// region growing and the composed call. Small synthetic inputs whose answer is known.
#include <catch2/catch.hpp>

#include "test_support.h"

#include "featurelines/errors.h"
#include "featurelines/segmentation.h"
#include "internal/parallel.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <vector>

using namespace featurelines;
using Catch::Matchers::Contains;

using featurelines::testing::Random;

namespace {

double squared_distance(const Vec3& a, const Vec3& b) {
  const double dx = double(a[0]) - double(b[0]);
  const double dy = double(a[1]) - double(b[1]);
  const double dz = double(a[2]) - double(b[2]);
  return dx * dx + dy * dy + dz * dz;
}

double dot(const Vec3& a, const Vec3& b) {
  return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
}

/// The k nearest by (distance, index), the point itself excluded: the definition.
std::vector<Index> brute_force_knn(const std::vector<Vec3>& points, Index i, int k) {
  std::vector<Index> others;
  for (Index j = 0; j < points.size(); ++j)
    if (j != i) others.push_back(j);
  std::sort(others.begin(), others.end(), [&](Index a, Index b) {
    const double da = squared_distance(points[i], points[a]);
    const double db = squared_distance(points[i], points[b]);
    return da < db || (da == db && a < b);
  });
  others.resize(std::size_t(k));
  return others;
}

std::vector<Index> as_vector(IndexRange r) { return std::vector<Index>(r.begin(), r.end()); }

template <class T>
void shuffle(std::vector<T>& v, std::uint64_t seed) {
  Random random(seed);
  for (std::size_t i = v.size(); i > 1; --i)
    std::swap(v[i - 1], v[std::size_t(random.next() % i)]);
}

/// Grid points on two perpendicular planes meeting at the crease x = z = 0 (the paper's
/// figure 8): plane z = 0 with x >= 0 and plane x = 0 with z > 0, spacing h.
std::vector<Vec3> perpendicular_planes(int n, double h) {
  std::vector<Vec3> points;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) points.emplace_back(float(i * h), float(j * h), 0.f);
  for (int j = 0; j < n; ++j)
    for (int i = 1; i < n; ++i) points.emplace_back(0.f, float(j * h), float(i * h));
  return points;
}

/// Points uniformly at random on the faces of the cube [-0.5, 0.5]^3, `per_face` each.
std::vector<Vec3> random_cube(int per_face, std::uint64_t seed) {
  Random random(seed);
  std::vector<Vec3> points;
  for (int face = 0; face < 6; ++face)
    for (int m = 0; m < per_face; ++m) {
      double c[3];
      const int axis = face / 2;
      c[axis] = face % 2 == 0 ? -0.5 : 0.5;
      c[(axis + 1) % 3] = random.uniform(-0.5, 0.5);
      c[(axis + 2) % 3] = random.uniform(-0.5, 0.5);
      points.emplace_back(float(c[0]), float(c[1]), float(c[2]));
    }
  return points;
}

/// Delaunay neighbours of local[0] among the 2D points `local`, by the empty-circle
/// property: a and b are neighbours of p when the circle through p, a, b holds no other
/// point (every Delaunay edge lies on such a triangle unless all points are collinear).
std::set<std::size_t> brute_force_delaunay_neighbors(
    const std::vector<std::array<double, 2>>& local) {
  std::set<std::size_t> result;
  const auto& p = local[0];
  for (std::size_t a = 1; a < local.size(); ++a)
    for (std::size_t b = a + 1; b < local.size(); ++b) {
      const double orientation = (local[a][0] - p[0]) * (local[b][1] - p[1]) -
                                 (local[a][1] - p[1]) * (local[b][0] - p[0]);
      if (std::abs(orientation) < 1e-14) continue;
      bool empty = true;
      for (std::size_t r = 1; r < local.size() && empty; ++r) {
        if (r == a || r == b) continue;
        // The classic in-circle determinant, rows relative to r: positive when r is
        // inside the circle of a counter-clockwise p, a, b.
        const double m[3][2] = {{p[0] - local[r][0], p[1] - local[r][1]},
                                {local[a][0] - local[r][0], local[a][1] - local[r][1]},
                                {local[b][0] - local[r][0], local[b][1] - local[r][1]}};
        double lift[3];
        for (int row = 0; row < 3; ++row) lift[row] = m[row][0] * m[row][0] + m[row][1] * m[row][1];
        const double incircle = m[0][0] * (m[1][1] * lift[2] - lift[1] * m[2][1]) -
                                m[0][1] * (m[1][0] * lift[2] - lift[1] * m[2][0]) +
                                lift[0] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        if (incircle * (orientation > 0 ? 1 : -1) > 1e-15) empty = false;
      }
      if (empty) {
        result.insert(a);
        result.insert(b);
      }
    }
  return result;
}

Segmentation run_growing(const IndexLists& rings, const std::vector<Vec3>& normals,
                         double alpha = 10, double beta = 25, std::uint64_t seed = 1) {
  SegmentationParameters parameters;
  parameters.alpha_degrees = alpha;
  parameters.beta_degrees = beta;
  parameters.seed = seed;
  return grow_regions(rings, normals, parameters);
}

IndexLists lists(const std::vector<std::vector<Index>>& v) {
  IndexLists result;
  for (const auto& l : v) result.append(l.begin(), l.end());
  return result;
}

/// Ids of the segments ordered by decreasing size (ties by id).
std::vector<Index> segments_by_size(const Segmentation& s) {
  std::vector<Index> ids(s.segment_count());
  for (Index i = 0; i < ids.size(); ++i) ids[i] = i;
  std::stable_sort(ids.begin(), ids.end(),
                   [&](Index a, Index b) { return s.segment_size[a] > s.segment_size[b]; });
  return ids;
}

void check_consistent(const Segmentation& s, std::size_t n) {
  REQUIRE(s.segment_of_point.size() == n);
  std::vector<Index> counted(s.segment_count(), 0);
  for (Index id : s.segment_of_point) {
    REQUIRE(id < s.segment_count());
    ++counted[id];
  }
  REQUIRE(counted == s.segment_size);
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

}  // namespace

TEST_CASE("knn: equals brute force on random points") {
  Random random(7);
  std::vector<Vec3> points;
  for (int i = 0; i < 600; ++i)
    points.emplace_back(float(random.uniform(-1, 1)), float(random.uniform(-1, 1)),
                        float(random.uniform(-1, 1)));
  const int k = 12;
  const IndexLists knn = k_nearest_neighbors(points, k);
  REQUIRE(knn.size() == points.size());
  for (Index i = 0; i < points.size(); ++i) {
    REQUIRE(knn[i].size() == std::size_t(k));
    REQUIRE(as_vector(knn[i]) == brute_force_knn(points, i, k));
  }
}

TEST_CASE("knn: ties are broken by index") {
  SECTION("integer grid in shuffled order") {
    std::vector<Vec3> points;
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 9; ++i) points.emplace_back(float(i), float(j), 0.f);
    shuffle(points, 3);
    // k = 6 and k = 10 cut through a ring of equidistant points almost everywhere.
    for (int k : {6, 10}) {
      const IndexLists knn = k_nearest_neighbors(points, k);
      for (Index i = 0; i < points.size(); ++i)
        REQUIRE(as_vector(knn[i]) == brute_force_knn(points, i, k));
    }
  }
  SECTION("duplicates come first, the point itself is left out") {
    Random random(11);
    std::vector<Vec3> points;
    for (int i = 0; i < 40; ++i)
      points.emplace_back(float(random.uniform()), float(random.uniform()), 0.f);
    for (int c = 0; c < 5; ++c) points.push_back(points[0]);  // indices 40..44
    const IndexLists knn = k_nearest_neighbors(points, 4);
    CHECK(as_vector(knn[0]) == std::vector<Index>{40, 41, 42, 43});
    CHECK(as_vector(knn[42]) == std::vector<Index>{0, 40, 41, 43});
    for (Index i = 0; i < points.size(); ++i)
      REQUIRE(as_vector(knn[i]) == brute_force_knn(points, i, 4));
  }
}

TEST_CASE("knn: too few points or a bad k throw InvalidInput") {
  std::vector<Vec3> points(7, Vec3(0, 0, 0));
  REQUIRE_THROWS_AS(k_nearest_neighbors(points, 15), InvalidInput);
  REQUIRE_THROWS_WITH(k_nearest_neighbors(points, 15),
                      Contains("7 points") && Contains("k+1 = 16"));
  REQUIRE_THROWS_AS(k_nearest_neighbors(points, 0), InvalidInput);
}

TEST_CASE("one_ring: interior points of a square grid") {
  const double h = 0.1;
  const int n = 15;
  std::vector<Vec3> points;
  // Off the origin, so the float coordinates are not exactly co-circular.
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) points.emplace_back(float(3 + i * h), float(-2 + j * h), 1.5f);
  const IndexLists rings = one_ring_neighborhoods(points, k_nearest_neighbors(points, 15));
  for (int j = 2; j < n - 2; ++j)
    for (int i = 2; i < n - 2; ++i) {
      const Index p = Index(j * n + i);
      const IndexRange ring = rings[p];
      INFO("grid point " << i << ", " << j);
      REQUIRE(ring.size() >= 4);
      REQUIRE(ring.size() <= 8);
      REQUIRE(std::is_sorted(ring.begin(), ring.end()));
      for (Index q : ring) {
        REQUIRE(q != p);
        const int di = int(q % n) - i, dj = int(q / n) - j;
        REQUIRE(di * di + dj * dj <= 2);
      }
      // The four axis neighbours are always Delaunay neighbours.
      for (Index q : {p - 1, p + 1, p - n, p + n})
        REQUIRE(std::find(ring.begin(), ring.end(), q) != ring.end());
    }
}

TEST_CASE("one_ring: equals the brute-force Delaunay neighbours on a random plane") {
  Random random(5);
  std::vector<Vec3> points;
  for (int i = 0; i < 800; ++i)
    points.emplace_back(float(random.uniform()), float(random.uniform()), 0.f);
  const int k = 15;
  const IndexLists knn = k_nearest_neighbors(points, k);
  const IndexLists rings = one_ring_neighborhoods(points, knn);
  int checked = 0;
  for (Index p = 0; p < points.size(); ++p) {
    const Vec3& c = points[p];
    if (c[0] < 0.15 || c[0] > 0.85 || c[1] < 0.15 || c[1] > 0.85) continue;
    std::vector<std::array<double, 2>> local{{double(c[0]), double(c[1])}};
    for (Index q : knn[p]) local.push_back({double(points[q][0]), double(points[q][1])});
    std::vector<Index> expected;
    for (std::size_t slot : brute_force_delaunay_neighbors(local))
      expected.push_back(knn[p][slot - 1]);
    std::sort(expected.begin(), expected.end());
    INFO("point " << p);
    REQUIRE(as_vector(rings[p]) == expected);
    ++checked;
  }
  REQUIRE(checked > 300);
}

TEST_CASE("one_ring: degenerate neighbourhoods") {
  SECTION("collinear points: the nearest on either side") {
    std::vector<Vec3> points;
    for (int i = 0; i < 20; ++i) points.emplace_back(0.5f * i, 0.25f * i, -0.1f * i);
    const IndexLists rings = one_ring_neighborhoods(points, k_nearest_neighbors(points, 6));
    CHECK(as_vector(rings[0]) == std::vector<Index>{1});
    CHECK(as_vector(rings[19]) == std::vector<Index>{18});
    for (Index i = 1; i < 19; ++i) CHECK(as_vector(rings[i]) == std::vector<Index>{i - 1, i + 1});
  }
  SECTION("coincident points: the k nearest") {
    std::vector<Vec3> points(10, Vec3(1, 2, 3));
    const IndexLists knn = k_nearest_neighbors(points, 5);
    const IndexLists rings = one_ring_neighborhoods(points, knn);
    for (Index i = 0; i < points.size(); ++i) {
      std::vector<Index> expected = as_vector(knn[i]);
      std::sort(expected.begin(), expected.end());
      CHECK(as_vector(rings[i]) == expected);
    }
  }
  SECTION("duplicates of p are skipped") {
    std::vector<Vec3> points;
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 7; ++i) points.emplace_back(float(i), float(j), 0.f);
    points.push_back(points[24]);  // index 49, a copy of the centre
    const IndexLists rings = one_ring_neighborhoods(points, k_nearest_neighbors(points, 8));
    const std::vector<Index> ring = as_vector(rings[24]);
    CHECK(std::find(ring.begin(), ring.end(), 49) == ring.end());
    CHECK(ring.size() >= 4);
  }
  SECTION("mismatched neighbour lists throw") {
    std::vector<Vec3> points(10, Vec3(0, 0, 0));
    REQUIRE_THROWS_AS(one_ring_neighborhoods(points, IndexLists{}), InvalidInput);
  }
}

TEST_CASE("normals: a noise-free plane gives the plane normal") {
  // A tilted plane far from the origin.
  const Vec3 u = Vec3(1, 2, 2) / 3.f, v = Vec3(2, 1, -2) / 3.f, normal = Vec3(2, -2, 1) / 3.f;
  const Vec3 origin(10, -5, 7);
  Random random(9);
  std::vector<Vec3> points;
  for (int i = 0; i < 1500; ++i)
    points.push_back(origin + float(random.uniform()) * u + float(random.uniform()) * v);
  const IndexLists knn = k_nearest_neighbors(points, 15);
  const IndexLists rings = one_ring_neighborhoods(points, knn);
  for (const IndexLists* neighborhoods : {&rings, &knn}) {
    const std::vector<Vec3> normals = estimate_normals(points, *neighborhoods);
    REQUIRE(normals.size() == points.size());
    for (const Vec3& n : normals) {
      REQUIRE(std::abs(n.norm() - 1) < 1e-6);
      REQUIRE(std::abs(dot(n, normal)) > std::cos(0.2 * M_PI / 180));
    }
  }
}

TEST_CASE("normals: invariant under rotation and translation") {
  // A curved patch (a paraboloid), so that the normals differ from point to point.
  Random random(13);
  std::vector<Vec3> points;
  for (int i = 0; i < 2000; ++i) {
    const double x = random.uniform(-1, 1), y = random.uniform(-1, 1);
    points.emplace_back(float(x), float(y), float(0.3 * (x * x - 0.5 * y * y)));
  }
  // A rotation (unit quaternion) and a translation.
  const double qw = 0.8, qx = 0.36, qy = 0.48, qz = 0;  // |q| = 1
  const double r[3][3] = {
      {1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)},
      {2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)},
      {2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)}};
  auto rotate = [&](const Vec3& p) {
    return Vec3(float(r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2]),
                float(r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2]),
                float(r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2]));
  };
  std::vector<Vec3> moved;
  for (const Vec3& p : points) moved.push_back(rotate(p) + Vec3(4, -3, 2));

  for (NormalEstimation variant : {NormalEstimation::one_ring_pca, NormalEstimation::knn_pca}) {
    SegmentationParameters parameters;
    parameters.normals = variant;
    const FirstOrderSegmentation a = segment_point_cloud(points, parameters);
    const FirstOrderSegmentation b = segment_point_cloud(moved, parameters);
    std::size_t same_ring = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (as_vector(a.one_rings[i]) != as_vector(b.one_rings[i])) continue;
      ++same_ring;
      INFO("point " << i);
      REQUIRE(std::abs(dot(rotate(a.normals[i]), b.normals[i])) > std::cos(0.05 * M_PI / 180));
    }
    // Rounding of the moved coordinates may flip a nearly co-circular choice, rarely.
    REQUIRE(same_ring >= points.size() * 99 / 100);
  }
}

TEST_CASE("normals: degenerate neighbourhoods give a finite unit vector") {
  std::vector<Vec3> line, same(8, Vec3(1, 1, 1));
  for (int i = 0; i < 8; ++i) line.emplace_back(float(i), float(2 * i), 0.f);
  for (const auto* points : {&line, &same}) {
    const std::vector<Vec3> normals = estimate_normals(*points, k_nearest_neighbors(*points, 4));
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const Vec3& n = normals[i];
      REQUIRE(std::isfinite(n[0]));
      REQUIRE(std::isfinite(n[1]));
      REQUIRE(std::isfinite(n[2]));
      REQUIRE(std::abs(n.norm() - 1) < 1e-6);
      if (points == &line) REQUIRE(std::abs(dot(n, Vec3(1, 2, 0) / std::sqrt(5.f))) < 1e-6);
    }
  }
}

TEST_CASE("region growing: the rule on hand-built graphs") {
  SECTION("equal normals over a one-directional 1-ring make one segment") {
    // Each 1-ring lists only the next point: growing must follow both directions.
    const IndexLists rings = lists({{1}, {2}, {3}, {4}, {}});
    const std::vector<Vec3> normals(5, Vec3(0, 0, 1));
    for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
      const Segmentation s = run_growing(rings, normals, 10, 25, seed);
      check_consistent(s, 5);
      REQUIRE(s.segment_count() == 1);
    }
  }
  SECTION("opposite normals are the same unoriented normal") {
    const IndexLists rings = lists({{1}, {0, 2}, {1}});
    const Segmentation s = run_growing(rings, {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(0, 0, 1)});
    REQUIRE(s.segment_count() == 1);
  }
  SECTION("a right angle between neighbours separates them") {
    const IndexLists rings = lists({{1}, {0, 2}, {1, 3}, {2}});
    const std::vector<Vec3> normals{Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(1, 0, 0)};
    const Segmentation s = run_growing(rings, normals);
    check_consistent(s, 4);
    REQUIRE(s.segment_count() == 2);
    REQUIRE(s.segment_of_point[0] == s.segment_of_point[1]);
    REQUIRE(s.segment_of_point[2] == s.segment_of_point[3]);
  }
  SECTION("beta stops a slow drift that alpha lets through") {
    // A chain whose normal turns 5 degrees per point: alpha = 10 never stops it, the
    // seed's reference normal with beta = 25 does.
    const int n = 40;
    std::vector<std::vector<Index>> chain(n);
    std::vector<Vec3> normals;
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) chain[std::size_t(i)].push_back(Index(i + 1));
      const double a = 5.0 * i * M_PI / 180;
      normals.emplace_back(float(std::cos(a)), float(std::sin(a)), 0.f);
    }
    for (std::uint64_t seed : {1, 7, 42}) {
      const Segmentation s = run_growing(lists(chain), normals, 10, 25, seed);
      check_consistent(s, n);
      REQUIRE(s.segment_count() >= 4);
      for (Index id = 0; id < s.segment_count(); ++id) {
        REQUIRE(s.segment_size[id] <= 11);  // within +-25 degrees of its seed
        // Each segment is a contiguous run of the chain.
        int first = n, last = -1;
        for (int i = 0; i < n; ++i)
          if (s.segment_of_point[std::size_t(i)] == id) first = std::min(first, i), last = i;
        REQUIRE(Index(last - first + 1) == s.segment_size[id]);
      }
    }
  }
  SECTION("a bad angle throws") {
    const IndexLists rings = lists({{1}, {0}});
    const std::vector<Vec3> normals(2, Vec3(0, 0, 1));
    REQUIRE_THROWS_AS(run_growing(rings, normals, 0, 25), InvalidInput);
    REQUIRE_THROWS_AS(run_growing(rings, normals, 10, 91), InvalidInput);
    REQUIRE_THROWS_AS(run_growing(rings, {Vec3(0, 0, 1)}), InvalidInput);
  }
}

TEST_CASE("region growing: two perpendicular grid planes (figure 8)") {
  const double h = 0.1;
  const int n = 24;
  const std::vector<Vec3> points = perpendicular_planes(n, h);
  const FirstOrderSegmentation result = segment_point_cloud(points, SegmentationParameters{});
  const Segmentation& s = result.segmentation;
  check_consistent(s, points.size());
  const std::vector<Index> order = segments_by_size(s);
  REQUIRE(order.size() >= 3);
  const Index big0 = order[0], big1 = order[1];
  // The two large segments hold most points.
  REQUIRE(s.segment_size[big0] + s.segment_size[big1] >= points.size() * 3 / 4);
  std::size_t crease = 0;
  std::set<Index> crease_segments;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double distance_to_crease = std::max(points[i][0], points[i][2]) / h;
    const Index id = s.segment_of_point[i];
    INFO("point " << i << " at " << distance_to_crease << " spacings from the crease");
    if (distance_to_crease > 2.01) REQUIRE((id == big0 || id == big1));
    if (distance_to_crease < 0.01) {
      ++crease;
      REQUIRE(id != big0);
      REQUIRE(id != big1);
      crease_segments.insert(id);
    }
  }
  REQUIRE(crease == std::size_t(n));
  // One large segment per plane.
  const std::size_t on_floor = std::size_t(10 * n + 10);          // (10h, 10h, 0)
  const std::size_t on_wall = std::size_t(n * n + 10 * (n - 1) + 9);  // (0, 10h, 10h)
  REQUIRE(s.segment_of_point[on_floor] != s.segment_of_point[on_wall]);
  // The paper: many small segments along the crease.
  REQUIRE(crease_segments.size() >= 2);
}

TEST_CASE("region growing: a randomly sampled cube has six large segments") {
  const int per_face = 700;
  const std::vector<Vec3> points = random_cube(per_face, 21);
  const FirstOrderSegmentation result = segment_point_cloud(points, SegmentationParameters{});
  check_consistent(result.segmentation, points.size());
  std::size_t large = 0;
  for (Index size : result.segmentation.segment_size)
    if (size > Index(per_face / 2)) ++large;
  REQUIRE(large >= 6);
  // A large segment is one face: points of another face join it only right at the
  // edge, where their 1-ring reaches over and tilts their normal towards this face.
  const double spacing = std::sqrt(1.0 / per_face);
  std::vector<std::vector<int>> face_count(result.segmentation.segment_count(),
                                           std::vector<int>(6));
  for (std::size_t i = 0; i < points.size(); ++i)
    ++face_count[result.segmentation.segment_of_point[i]][int(i) / per_face];
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Index id = result.segmentation.segment_of_point[i];
    if (result.segmentation.segment_size[id] <= Index(per_face / 2)) continue;
    const auto& count = face_count[id];
    const int face = int(std::max_element(count.begin(), count.end()) - count.begin());
    if (int(i) / per_face == face) continue;
    const int axis = face / 2;
    const double to_edge = 0.5 - std::abs(double(points[i][axis]));
    INFO("point " << i << " of face " << int(i) / per_face << " in the segment of face " << face);
    REQUIRE(to_edge < 1.5 * spacing);
  }
}

TEST_CASE("segmentation: the parallel paths give the serial result, with 1 and 2 threads") {
  // Below internal/parallel.h's threshold every loop runs serially; lowered to 0, the
  // parallel paths (block gathers, parallel region growing, k-NN) run on this small cloud.
  std::vector<Vec3> points = random_cube(500, 4);
  const std::vector<Vec3> grid = perpendicular_planes(20, 0.1);
  points.insert(points.end(), grid.begin(), grid.end());
  SegmentationParameters parameters;
  parameters.seed = 99;
  const int threads_before = omp_get_max_threads();
  const FirstOrderSegmentation serial = segment_point_cloud(points, parameters);
  std::vector<FirstOrderSegmentation> parallel;
  {
    const detail::ParallelMinimumForTests everything_parallel(0);
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      parallel.push_back(segment_point_cloud(points, parameters));
    }
  }
  omp_set_num_threads(threads_before);
  // The spacing step 1 carries forward is that of its 1-rings in the input order.
  REQUIRE(serial.point_spacing == point_spacing(points, serial.one_rings));
  for (const FirstOrderSegmentation& other : parallel) {
    REQUIRE(serial.point_spacing == other.point_spacing);
    REQUIRE(serial.one_rings.offsets == other.one_rings.offsets);
    REQUIRE(serial.one_rings.items == other.one_rings.items);
    REQUIRE(same_bits(serial.normals, other.normals));
    REQUIRE(serial.segmentation.segment_of_point == other.segmentation.segment_of_point);
    REQUIRE(serial.segmentation.segment_size == other.segmentation.segment_size);
  }
}

TEST_CASE("segmentation: deterministic across runs and thread counts") {
  std::vector<Vec3> points = random_cube(500, 4);
  const std::vector<Vec3> grid = perpendicular_planes(20, 0.1);
  points.insert(points.end(), grid.begin(), grid.end());
  SegmentationParameters parameters;
  parameters.seed = 99;
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(1);
  const FirstOrderSegmentation one = segment_point_cloud(points, parameters);
  omp_set_num_threads(2);
  const FirstOrderSegmentation two = segment_point_cloud(points, parameters);
  const FirstOrderSegmentation again = segment_point_cloud(points, parameters);
  omp_set_num_threads(threads_before);
  for (const FirstOrderSegmentation* other : {&two, &again}) {
    REQUIRE(one.one_rings.offsets == other->one_rings.offsets);
    REQUIRE(one.one_rings.items == other->one_rings.items);
    REQUIRE(same_bits(one.normals, other->normals));
    REQUIRE(one.segmentation.segment_of_point == other->segmentation.segment_of_point);
    REQUIRE(one.segmentation.segment_size == other->segmentation.segment_size);
  }
  // The seed matters, and every seed gives a complete segmentation.
  parameters.seed = 100;
  const FirstOrderSegmentation reseeded = segment_point_cloud(points, parameters);
  check_consistent(reseeded.segmentation, points.size());
  REQUIRE(reseeded.segmentation.segment_of_point != one.segmentation.segment_of_point);
}

TEST_CASE("segmentation: the normal estimation variants") {
  const std::vector<Vec3> points = random_cube(400, 8);
  SECTION("input normals are used as given (after normalisation)") {
    SegmentationParameters parameters;
    parameters.normals = NormalEstimation::input;
    // All the same: the whole cube is then one segment, although its faces differ.
    const std::vector<Vec3> normals(points.size(), Vec3(0, 0, 3));
    const FirstOrderSegmentation result = segment_point_cloud(points, parameters, &normals);
    REQUIRE(result.segmentation.segment_count() == 1);
    REQUIRE(result.normals[0] == Vec3(0, 0, 1));
  }
  SECTION("knn_pca separates the faces too") {
    SegmentationParameters parameters;
    parameters.normals = NormalEstimation::knn_pca;
    const FirstOrderSegmentation result = segment_point_cloud(points, parameters);
    std::size_t large = 0;
    for (Index size : result.segmentation.segment_size)
      if (size > 200) ++large;
    REQUIRE(large >= 6);
  }
}

TEST_CASE("segmentation: bad input throws InvalidInput with a clear message") {
  const std::vector<Vec3> cube = random_cube(10, 2);
  SegmentationParameters parameters;
  SECTION("empty") {
    REQUIRE_THROWS_AS(segment_point_cloud({}, parameters), InvalidInput);
    REQUIRE_THROWS_WITH(segment_point_cloud({}, parameters), Contains("empty"));
  }
  SECTION("too few points") {
    const std::vector<Vec3> seven(cube.begin(), cube.begin() + 7);
    REQUIRE_THROWS_WITH(segment_point_cloud(seven, parameters),
                        "the point cloud has 7 points; at least k+1 = 16 are needed");
  }
  SECTION("k too small") {
    parameters.k = 3;
    REQUIRE_THROWS_AS(segment_point_cloud(cube, parameters), InvalidInput);
    REQUIRE_THROWS_WITH(segment_point_cloud(cube, parameters), Contains("k >= 4"));
  }
  SECTION("non-finite coordinates") {
    std::vector<Vec3> bad = cube;
    bad[17][1] = std::numeric_limits<float>::quiet_NaN();
    REQUIRE_THROWS_WITH(segment_point_cloud(bad, parameters), Contains("point 17"));
    bad[17][1] = std::numeric_limits<float>::infinity();
    REQUIRE_THROWS_AS(segment_point_cloud(bad, parameters), InvalidInput);
  }
  SECTION("angles outside (0, 90]") {
    for (double angle : {0.0, -5.0, 90.5, std::numeric_limits<double>::quiet_NaN()}) {
      SegmentationParameters a = parameters, b = parameters;
      a.alpha_degrees = angle;
      b.beta_degrees = angle;
      REQUIRE_THROWS_WITH(segment_point_cloud(cube, a), Contains("alpha"));
      REQUIRE_THROWS_WITH(segment_point_cloud(cube, b), Contains("beta"));
    }
    parameters.alpha_degrees = 90;
    parameters.beta_degrees = 90;
    REQUIRE_NOTHROW(segment_point_cloud(cube, parameters));
  }
  SECTION("input normals missing, miscounted or zero") {
    parameters.normals = NormalEstimation::input;
    REQUIRE_THROWS_WITH(segment_point_cloud(cube, parameters), Contains("no normals"));
    std::vector<Vec3> normals(cube.size() - 1, Vec3(0, 0, 1));
    REQUIRE_THROWS_WITH(segment_point_cloud(cube, parameters, &normals),
                        Contains("59 input normals for 60 points"));
    normals.push_back(Vec3(0, 0, 0));
    REQUIRE_THROWS_WITH(segment_point_cloud(cube, parameters, &normals), Contains("normal 59"));
  }
  SECTION("collinear or coincident points") {
    std::vector<Vec3> line, same(30, Vec3(1, 2, 3));
    for (int i = 0; i < 30; ++i) line.emplace_back(0.1f * i + 100, -0.2f * i, 0.3f * i);
    REQUIRE_THROWS_WITH(segment_point_cloud(line, parameters), Contains("collinear"));
    REQUIRE_THROWS_WITH(segment_point_cloud(same, parameters), Contains("coincide"));
  }
}

// ---------------------------------------------------------------------------------------
// estimate_noise_level and NormalEstimation::automatic

namespace {

void add_noise(std::vector<Vec3>& points, double sigma, std::uint64_t seed) {
  Random random(seed);
  for (Vec3& p : points)
    for (int i = 0; i < 3; ++i) p[i] += float(sigma * random.gaussian());
}

}  // namespace

TEST_CASE("noise level: exact plane samples give about 0 and noisy ones clearly more") {
  const double h = 0.1;
  std::vector<Vec3> plane;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) plane.emplace_back(float(i * h), float(j * h), 0.f);
  const double clean = estimate_noise_level(plane, k_nearest_neighbors(plane, 15));
  CHECK(clean >= 0.0);
  CHECK(clean < 1e-4);
  std::vector<Vec3> noisy = plane;
  add_noise(noisy, 0.3 * h, 5);
  const double noise = estimate_noise_level(noisy, k_nearest_neighbors(noisy, 15));
  INFO("clean " << clean << ", noisy " << noise);
  CHECK(noise > 0.05);
  SECTION("a list per point is needed") {
    const IndexLists knn = k_nearest_neighbors(plane, 15);
    std::vector<Vec3> fewer(plane.begin(), plane.end() - 1);
    CHECK_THROWS_AS(estimate_noise_level(fewer, knn), InvalidInput);
  }
}

TEST_CASE("noise level: fine detail over most of a clean cloud is not noise") {
  // A plane whose first 18 of 30 columns carry a corrugation of wavelength 4 spacings:
  // a neighbourhood there spans a whole wave, so its plane-fit residual is large (the
  // median sample lies on it), yet no point is off its surface.
  const double h = 0.1;
  const double pi = 3.14159265358979323846;
  std::vector<Vec3> points;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) {
      const double z = i < 18 ? 0.3 * h * std::sin(2 * pi * i / 4.0 + 0.5) : 0.0;
      points.emplace_back(float(i * h), float(j * h), float(z));
    }
  const SegmentationParameters parameters;
  const double clean = estimate_noise_level(points, k_nearest_neighbors(points, 15));
  INFO("clean noise level " << clean);
  CHECK(clean < parameters.noise_threshold);
  std::vector<Vec3> noisy = points;
  add_noise(noisy, 0.2 * h, 3);
  const double noise = estimate_noise_level(noisy, k_nearest_neighbors(noisy, 15));
  INFO("noisy noise level " << noise);
  CHECK(noise > parameters.noise_threshold);
}

TEST_CASE("noise level: automatic normals pick one_ring_pca when clean and knn_pca when noisy") {
  const double h = 0.1;
  std::vector<Vec3> points = perpendicular_planes(24, h);
  SegmentationParameters parameters;
  parameters.normals = NormalEstimation::automatic;
  const FirstOrderSegmentation clean = segment_point_cloud(points, parameters);
  INFO("clean noise level " << clean.noise_level);
  CHECK(clean.noise_level < parameters.noise_threshold);
  CHECK(clean.normals_used == NormalEstimation::one_ring_pca);
  add_noise(points, 0.3 * h, 11);
  const FirstOrderSegmentation noisy = segment_point_cloud(points, parameters);
  INFO("noisy noise level " << noisy.noise_level);
  CHECK(noisy.noise_level > parameters.noise_threshold);
  CHECK(noisy.normals_used == NormalEstimation::knn_pca);
}

namespace {

/// Scan lines y = 0, 4, 8, 12, 16 in the plane z = 0, a point every 0.2 along x in
/// [0, 20], each moved by up to 0.02 across the line and off the plane: the 15 nearest
/// neighbours of a point all lie on its own line (the next one is 20 points away).
std::vector<Vec3> scan_lines_in_plane() {
  Random random(7);
  std::vector<Vec3> points;
  for (int line = 0; line < 5; ++line)
    for (int i = 0; i <= 100; ++i)
      points.emplace_back(float(0.2 * i), float(4.0 * line + random.uniform(-0.02, 0.02)),
                          float(random.uniform(-0.02, 0.02)));
  return points;
}

/// The line (0..4) a point of scan_lines_in_plane lies on.
int line_of_point(const Vec3& p) { return int(std::lround(p[1] / 4.0)); }

Vec3 unit_normal_of(const std::vector<Vec3>& points, Index i, IndexRange list) {
  IndexLists one;
  one.offsets.assign(points.size() + 1, 0);
  for (std::size_t j = i + 1; j <= points.size(); ++j) one.offsets[j] = Index(list.size());
  one.items.assign(list.begin(), list.end());
  return estimate_normals(points, one)[i];
}

}  // namespace

TEST_CASE("neighbours across scan lines: half from the next lines, both sides", "[segmentation][scan_lines]") {
  const std::vector<Vec3> points = scan_lines_in_plane();
  const IndexLists nearest = k_nearest_neighbors(points, 15);
  const Index middle = 2 * 101 + 50;  // line y = 8, x = 10
  for (Index q : nearest[middle]) REQUIRE(line_of_point(points[q]) == 2);

  const IndexLists across = neighbors_across_scan_lines(points, nearest);
  REQUIRE(across.size() == nearest.size());
  for (std::size_t i = 0; i < points.size(); ++i) REQUIRE(across[i].size() == nearest[i].size());
  // The nearest 8 stay; 7 come from the lines y = 4 and y = 12, at least 3 from each.
  const IndexRange list = across[middle];
  for (std::size_t j = 0; j < 8; ++j) REQUIRE(list[j] == nearest[middle][j]);
  int below = 0, above = 0;
  for (std::size_t j = 8; j < list.size(); ++j) {
    const int line = line_of_point(points[list[j]]);
    REQUIRE((line == 1 || line == 3));
    (line == 1 ? below : above) += 1;
    // The nearest of the next line: within 1 of x = 10.
    REQUIRE(std::abs(points[list[j]][0] - 10.0f) <= 1.0f);
  }
  REQUIRE(below >= 3);
  REQUIRE(above >= 3);
  // The outer line has a next line on one side only: all 7 from it.
  const IndexRange outer = across[50];
  for (std::size_t j = 8; j < outer.size(); ++j) REQUIRE(line_of_point(points[outer[j]]) == 1);

  // Its plane is the surface's: the normal within 1 degree of z (about the line alone it
  // follows the jitter).
  const Vec3 n = unit_normal_of(points, middle, list);
  REQUIRE(std::abs(n[2]) > std::cos(1.0 * M_PI / 180));

  // The 1-rings link the middle line to both next lines (each point's own Delaunay
  // neighbours reach one side or the other, as the jitter leaves it); along the line alone
  // they would not.
  const IndexLists rings = one_ring_neighborhoods(points, across);
  const IndexLists rings_along = one_ring_neighborhoods(points, nearest);
  int links_below = 0, links_above = 0, links_along = 0;
  for (Index i = 2 * 101; i < 3 * 101; ++i) {
    for (Index q : rings[i]) {
      links_below += line_of_point(points[q]) == 1;
      links_above += line_of_point(points[q]) == 3;
    }
    for (Index q : rings_along[i]) links_along += line_of_point(points[q]) != 2;
  }
  REQUIRE(links_below >= 10);
  REQUIRE(links_above >= 10);
  REQUIRE(links_along == 0);
}

TEST_CASE("neighbours across scan lines: an even sample keeps its lists", "[segmentation][scan_lines]") {
  Random random(3);
  std::vector<Vec3> points;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      points.emplace_back(float(i + random.uniform(-0.3, 0.3)), float(j + random.uniform(-0.3, 0.3)),
                          float(random.uniform(-0.05, 0.05)));
  const IndexLists nearest = k_nearest_neighbors(points, 15);
  const IndexLists across = neighbors_across_scan_lines(points, nearest);
  REQUIRE(across.offsets == nearest.offsets);
  REQUIRE(across.items == nearest.items);
}

TEST_CASE("neighbours across scan lines: excluded points are never taken", "[segmentation][scan_lines]") {
  const std::vector<Vec3> points = scan_lines_in_plane();
  std::vector<char> excluded(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) excluded[i] = line_of_point(points[i]) == 1;
  const IndexLists nearest = k_nearest_neighbors(points, 15);
  const IndexLists across = neighbors_across_scan_lines(points, nearest, &excluded);
  const Index middle = 2 * 101 + 50;
  for (std::size_t j = 8; j < across[middle].size(); ++j)
    REQUIRE(line_of_point(points[across[middle][j]]) == 3);
  // An excluded point keeps its list.
  const Index on_excluded = 101 + 50;
  REQUIRE(std::equal(across[on_excluded].begin(), across[on_excluded].end(),
                     nearest[on_excluded].begin()));
  std::vector<char> wrong(3, 0);
  REQUIRE_THROWS_AS(neighbors_across_scan_lines(points, nearest, &wrong), InvalidInput);
}

TEST_CASE("segment_point_cloud on scan lines: one segment for the plane", "[segmentation][scan_lines]") {
  const std::vector<Vec3> points = scan_lines_in_plane();
  SegmentationParameters parameters;
  parameters.normals = NormalEstimation::knn_pca;
  const FirstOrderSegmentation with = segment_point_cloud(points, parameters);
  REQUIRE(with.across_scan_line_count > points.size() / 2);
  std::size_t largest = 0;
  for (Index s : with.segmentation.segment_size) largest = std::max<std::size_t>(largest, s);
  REQUIRE(largest > points.size() * 3 / 4);
  parameters.adapt_to_scan_lines = false;
  const FirstOrderSegmentation without = segment_point_cloud(points, parameters);
  REQUIRE(without.across_scan_line_count == 0);
  std::size_t largest_without = 0;
  for (Index s : without.segmentation.segment_size)
    largest_without = std::max<std::size_t>(largest_without, s);
  // Without, each line is a segment of its own at most.
  REQUIRE(largest_without <= 101);
}
