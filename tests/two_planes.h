// Two grid planes meeting at a crease of known angle, segmented by hand: the scene of the
// tests of vertex refinement and of step 7 composed (test_refine_vertices.cpp,
// test_polish.cpp).
#pragma once

#include "featurelines/segment_graph.h"
#include "featurelines/segmentation.h"

#include <cmath>
#include <vector>

namespace fixtures {

using featurelines::FirstOrderSegmentation;
using featurelines::Index;
using featurelines::IndexLists;
using featurelines::Segmentation;
using featurelines::SegmentGraph;
using featurelines::Vec3;
using featurelines::build_segment_graph;
using featurelines::estimate_normals;
using featurelines::k_nearest_neighbors;
using featurelines::one_ring_neighborhoods;

/// A grid (spacing 1, n x n) on the floor z = 0 with x >= 0, and a second grid sharing the
/// crease x = z = 0 in the direction (-cos a, 0, sin a) from it, a = 180 - `angle` degrees
/// (angle 90: the wall x = 0, z >= 0). Floor points first (index y * n + x), then the
/// second plane (index n * n + y * (n - 1) + t - 1).
struct TwoPlanes {
  std::vector<Vec3> points;
  FirstOrderSegmentation step1;
  SegmentGraph g_all;
  int n = 0;
  /// Segments: 0 the floor without the crease, 1 the other plane, 2 + y the crease point y.
  Index crease_segment(int y) const { return Index(2 + y); }
};

inline TwoPlanes two_planes(int n, double angle_degrees) {
  TwoPlanes s;
  s.n = n;
  const double a = (180.0 - angle_degrees) * M_PI / 180.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) s.points.emplace_back(float(x), float(y), 0.0f);
  for (int y = 0; y < n; ++y)
    for (int t = 1; t < n; ++t)
      s.points.emplace_back(float(t * std::cos(a)), float(y), float(t * std::sin(a)));
  // k = 4: every point's 4 nearest neighbours are its grid neighbours at distance 1 (ties
  // at sqrt 2 on the grid borders only), so the normals away from the crease are exact.
  const IndexLists knn = k_nearest_neighbors(s.points, 4);
  s.step1.one_rings = one_ring_neighborhoods(s.points, knn);
  s.step1.normals = estimate_normals(s.points, s.step1.one_rings);
  Segmentation& seg = s.step1.segmentation;
  seg.segment_size.assign(std::size_t(2 + n), 0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) seg.segment_of_point.push_back(x == 0 ? Index(2 + y) : 0);
  seg.segment_of_point.resize(s.points.size(), 1);
  for (Index id : seg.segment_of_point) ++seg.segment_size[id];
  s.g_all = build_segment_graph(s.points, s.step1.one_rings, seg, 10);
  return s;
}

}  // namespace fixtures
