// Step 7 (ours, not in the paper): moving the line vertices onto the crease.
//
// A representative point is the mean of a small segment, which may lie up to a couple of
// sample spacings to one side of the sharp edge. The points of the large segments around it
// are accurate planes (their 1-ring normals agree), so the edge is where the two nearest
// planes meet: each vertex is moved to the nearest point of that intersection line.
#pragma once

#include "featurelines/crease_test.h"
#include "featurelines/feature_graph.h"
#include "featurelines/segment_graph.h"
#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

struct RefinementParameters {
  /// 1-ring steps from a segment's points within which the large segments' points are fitted.
  int rings = 3;
  /// Planes closer than this angle (degrees) meet at no well-defined line: no move.
  double min_plane_angle_degrees = 10.0;
  /// A move longer than this factor times the segment's radius (RMS distance of its points
  /// to its mean, at least the local sample spacing) is refused as implausible.
  double max_move_factor = 3.0;
  /// Vertices whose two planes meet at less than this angle (degrees) lie on no crease the
  /// user asked for: they are removed from the graph. 0 keeps every vertex.
  double min_crease_angle_degrees = 0.0;
  /// Ours (issue 11): also remove the vertices whose two-scale crease angle
  /// (crease_test.h) is below min_crease_angle_degrees: a smooth bend, not a crease. A gap
  /// of one or two such vertices in a crease (each way along the line reaches, within two
  /// edges, a passing vertex with a further passing neighbour) stays: near a corner the
  /// outer fit sees a third face.
  bool two_scale_crease_test = false;
  /// Ours (issue 11), with two_scale_crease_test: a vertex on a clear crease by the test
  /// (twice min_crease_angle_degrees, its centroid within 1.5 spacings of both fitted
  /// planes) stays without the check of min_crease_angle_degrees between the planes of its
  /// two best-supported large segments. On curved parts that check is wrong where two large
  /// segments of one cylinder or plane (near parallel) outnumber the face across the
  /// crease. The pipeline sets it (PolishContext::crease_test_decides) where step 1's
  /// normals are 1-ring or k-nearest; with normals over more than k neighbours (the
  /// noisiest clouds) the test's measurements are disturbed (thin walls within its outer
  /// scale) and both checks apply.
  bool crease_test_decides = false;
  CreaseTestParameters crease_test;
};

/// Moves each vertex of `graph` that is a segment (index < g_all.vertex_count()) onto the
/// intersection line of the planes of the two large segments with the most points in its
/// neighbourhood (the graph's positions move). Other vertices and vertices without two such
/// planes stay. Vertices on too shallow a crease are removed from `graph`.
/// `crease_angles`, if given, receives the two-scale crease angle per slot (NaN where none
/// was measured, and at the gap vertices kept in a crease). Deterministic.
void refine_vertices(FeatureGraph& graph, const std::vector<Vec3>& points,
                     const FirstOrderSegmentation& step1, const SegmentGraph& g_all,
                     const RefinementParameters& parameters,
                     std::vector<float>* crease_angles = nullptr);

}  // namespace featurelines
