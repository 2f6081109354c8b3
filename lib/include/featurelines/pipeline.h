// Algorithm 1 of Demarsin et al. 2005 as one call: point cloud in, feature lines out.
#pragma once

#include "featurelines/mesh.h"
#include "featurelines/parameters.h"
#include "featurelines/types.h"

#include <functional>
#include <string>
#include <vector>

namespace featurelines {

/// Vertices and edges of one graph of Table 1.
struct GraphSize {
  std::size_t vertices = 0;
  std::size_t edges = 0;
};

/// What the paper's Tables 1 and 2 show, for one run.
struct Report {
  std::size_t point_count = 0;
  std::size_t segment_count = 0;
  std::size_t small_segment_count = 0;
  std::size_t large_segment_size = 0;  ///< the small/large threshold that was used
  const char* normals = "";            ///< the normal estimation used ("1-ring PCA", ...)
  double noise_level = 0;              ///< measured when the normals were chosen automatically
  std::size_t outlier_count = 0;       ///< points set aside as off the surface (outliers.h)
  std::size_t border_point_count = 0;  ///< points on the border of the scanned region
  std::size_t border_vertex_count = 0; ///< line vertices dropped as on that border
  double spread_ratio = 1;             ///< how evenly the neighbours spread (1: even)
  // Table 1.
  GraphSize g_all;
  GraphSize g_large_neighbors;
  GraphSize g_pruned_mst;
  GraphSize g_pruned_branches;
  GraphSize g_grown_wrong_endings;  ///< G_grown^1: after removal of wrong endings
  GraphSize g_grown;                ///< G_grown^2: after grow and connect
  GraphSize g_clean;
  GraphSize g_polished;  ///< ours, step 7: the output (equal to g_clean without polishing)
  // Table 2, seconds of wall time per step.
  double seconds_segmentation = 0;
  double seconds_g_all = 0;  ///< G_all and G_large_neighbors
  double seconds_pruned_mst = 0;
  double seconds_pruned_branches = 0;
  double seconds_wrong_endings = 0;
  double seconds_grow_connect = 0;
  double seconds_clean = 0;
  double seconds_polish = 0;  ///< ours, step 7
};

/// Table 1 (graph sizes) as aligned text, one row for edges and one for vertices.
std::string format_table1(const Report& report);
/// Table 2 (time per step) as aligned text.
std::string format_table2(const Report& report);

/// The segment id of a line vertex that represents no segment.
constexpr Index kNoSegment = ~Index(0);

/// The result of a run.
struct Result {
  /// The feature lines: representative points of the segments on the lines, and edges;
  /// per-vertex data as named properties (kLineSegmentProperty, ...).
  LineMesh lines;
  /// With Parameters::border_lines: the border of the scanned region (data_borders.h), its
  /// points joined along the border. Empty otherwise.
  LineMesh border_lines;
  /// Segment id of each vertex of `lines`; kNoSegment for a corner made by close_gaps.
  std::vector<Index> line_vertex_segment;
  /// The crease angle (degrees) measured at each vertex of `lines` by the two-scale crease
  /// test (crease_test.h): the angle of the normal jump, 0-180. A vertex where nothing
  /// could be measured (a corner made by close_gaps) has the mean of its neighbours'.
  /// The same values are the vertex property kLineCreaseAngleProperty of `lines`.
  std::vector<float> line_vertex_crease_angle;
  /// Per input point: the estimated unit normal (unoriented) and its segment id.
  std::vector<Vec3> normals;
  std::vector<Index> segment_of_point;
  /// Per segment: 1 if large (a smooth patch), 0 if small (a feature candidate).
  std::vector<char> segment_is_large;
  Report report;
};

/// Runs the six steps of Algorithm 1.
/// \throw InvalidInput on an empty cloud, fewer points than k+1, non-finite coordinates,
///        or parameters out of range. A planar cloud is valid and gives no lines.
Result extract_feature_lines(const std::vector<Vec3>& points, const Parameters& parameters,
                             const Progress& progress = {},
                             const std::vector<Vec3>* input_normals = nullptr);

/// The same on an OpenMesh container.
Result extract_feature_lines(const PointCloudMesh& cloud, const Parameters& parameters,
                             const Progress& progress = {});

/// Publishes the per-point results on the cloud: vertex normals, and the named vertex
/// property "v:segment" (int) with the segment id.
void store_point_results(PointCloudMesh& cloud, const Result& result);

/// Decomposes the lines into polylines: maximal chains between vertices whose degree is not
/// 2. A closed loop is returned with its first vertex repeated at the end. Deterministic.
std::vector<std::vector<Index>> polylines(const LineMesh& lines);

/// The face loops of the lines: the closed cycles that bound a surface patch, e.g. the six
/// squares of a cube's twelve creases. Found by tracing the faces of the line graph embedded
/// on the part's surface: at each junction the lines are ordered around the junction's
/// normal (estimated from its lines, oriented consistently from junction to junction), and
/// a face turns from each line to the next one in that order. Open ends and bridges bound
/// no patch and are left out; a cycle traced twice (a lone loop, seen from both sides) is
/// returned once. Each loop repeats its first vertex at the end, as in polylines().
/// Deterministic. Parts that are not close to a sphere topologically (a torus, a scan with
/// one side missing) may give a loop around a hole or none for a patch bounded by two loops.
std::vector<std::vector<Index>> face_loops(const LineMesh& lines);

}  // namespace featurelines
