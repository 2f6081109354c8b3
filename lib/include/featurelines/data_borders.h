// Ours, after step 7 (issue 12): the border of the scanned region. A scan ends somewhere:
// at the edge of the field of view, at a hole, at an occlusion silhouette. There the
// segments are small too (one-sided neighbourhoods), and the paper's method traces the
// border as if it were a crease. A point is on the data border when its 1-ring, seen in
// its tangent plane, leaves an angular gap wider than a half-turn's worth: an interior
// point of a Delaunay triangulation is surrounded (gaps < 180 degrees), a border point is
// on the hull of its neighbourhood.
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/mesh.h"
#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

/// The border points and the edges along the border.
struct DataBorder {
  std::vector<char> is_border;  ///< per point
  std::vector<Edge> edges;      ///< 1-ring edges between two border points, a < b, sorted
  std::size_t point_count = 0;
};

/// The border of the scanned region: the points on the hull of their own projected
/// neighbourhood (FirstOrderSegmentation::on_hull, found with the 1-rings: a point inside
/// the sampled region is surrounded by its neighbours, also at a crease, where their
/// least-squares plane lies between the two faces), and the 1-ring edges between them.
DataBorder find_data_border(const IndexLists& one_rings, const std::vector<char>& on_hull);

/// Removes from the graph every vertex whose segment lies on the data border: at least
/// half of its points are border points or 1-ring neighbours of one. Vertex slots at or
/// beyond `segment_count` (corners made by close_gaps) are kept. Returns the removed
/// vertices' count; `removed` (if given) receives the removed edges between them.
std::size_t remove_border_vertices(FeatureGraph& graph, const DataBorder& border,
                                   const IndexLists& one_rings, const Segmentation& segmentation,
                                   std::vector<Edge>* removed = nullptr);

/// The border as lines: its points as vertices (in index order), its edges.
LineMesh border_line_mesh(const std::vector<Vec3>& points, const DataBorder& border);

}  // namespace featurelines
