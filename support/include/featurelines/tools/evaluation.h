// Scoring feature lines (or flagged points) against ground-truth sharp curves. The same
// scorer serves the tests and the benchmark.
#pragma once

#include "featurelines/pipeline.h"
#include "featurelines/tools/sampling.h"

#include <vector>

namespace featurelines::tools {

struct Score {
  double precision = 0;  ///< share of the output within tau of a true edge
  double recall = 0;     ///< share of the true edge length with output within tau
  double f1 = 0;
  // Topology of polylines (zero for point outputs).
  std::size_t open_ends = 0;   ///< vertices of degree 1
  std::size_t junctions = 0;   ///< vertices of degree >= 3
  std::size_t components = 0;  ///< connected components with at least one edge
};

/// Lines are sampled finely (step tau/10) for precision; the truth likewise for recall.
/// Each sample is the midpoint of a piece of an edge and weighs the piece's length, so both
/// shares are shares of length. Distances are exact point-to-segment distances: precision
/// asks for a true segment within tau, recall for an output edge within tau. An empty side
/// scores 0. \throw InvalidInput unless tau > 0.
Score score_lines(const LineMesh& lines, const std::vector<LineSegment>& truth, double tau);
/// Precision over the flagged points themselves.
Score score_points(const std::vector<Vec3>& flagged, const std::vector<LineSegment>& truth,
                   double tau);

/// Largest distance from a vertex of `lines` to the truth.
double max_vertex_distance(const LineMesh& lines, const std::vector<LineSegment>& truth);

/// For each closed true curve: whether the output closes around it, i.e. the output edges
/// within tau of the curve contain a cycle that runs along the whole curve. Exactly: (1)
/// every sample of the curve (step tau/10) is within tau of an output edge, and (2) among
/// the output edges lying wholly within tau of the curve, with each vertex mapped to the
/// arc length of its closest curve point, some cycle advances by a non-zero multiple of the
/// curve's length (it winds around the curve, rather than going out and back). Curves whose
/// last point is not their first are not counted. Returns the number of curves recovered.
std::size_t closed_loops_recovered(const LineMesh& lines,
                                   const std::vector<std::vector<Vec3>>& closed_curves,
                                   double tau);

}  // namespace featurelines::tools
