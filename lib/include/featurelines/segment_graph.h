// Step 2 of Algorithm 1: the graph G_all of all segments and G_large_neighbors
// (paper sections 2.3 and 2.6.4).
#pragma once

#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

/// G_all: a vertex per segment, an edge between two segments when a point of one has a
/// point of the other in its 1-ring.
struct SegmentGraph {
  std::vector<Vec3> representative_point;  ///< mean of the segment's points
  std::vector<Index> size;                 ///< number of points of the segment
  std::vector<char> is_large;              ///< size >= the small/large threshold
  IndexLists neighbors;                    ///< adjacent segments, sorted by index
  Index large_segment_size = 0;            ///< the threshold that was used

  std::size_t vertex_count() const { return size.size(); }
  std::size_t edge_count() const { return neighbors.items.size() / 2; }
};

/// The paper's small/large threshold: the mean segment size. A segment is large when its
/// size is at least n / segments, i.e. (sizes being integers) at least ceil(n / segments).
Index mean_segment_size(const Segmentation& segmentation);

/// The threshold used when none is given: the paper's mean segment size, but at most half
/// the point-weighted median segment size (the size of the segment that holds the median
/// point, points ordered by the size of their segment). The mean assumes many small
/// segments along the creases; with exact normals (a CAD model's) region growing makes one
/// segment per face and nothing else, the mean is then a typical face's size, and every
/// face below it would count as small (no line at all). Where small segments are many,
/// the mean is far below that median and the paper's rule is unchanged. The cap is never
/// below 2, so that a cloud made mostly of one-point segments (very noisy normals) keeps
/// the paper's threshold.
/// `outlier_count` one-point segments are outliers set aside (outliers.h): no segments of
/// the surface, so neither in the mean nor in the median.
Index automatic_large_segment_size(const Segmentation& segmentation,
                                   std::size_t outlier_count = 0);

/// Builds G_all. `large_segment_size` 0 selects the paper's heuristic (mean segment size:
/// large when size >= n/segments, recorded as the integer threshold ceil(n/segments)).
/// \throw InvalidInput on an empty cloud, arrays of different lengths, labels or 1-ring
///        entries out of range, sizes that are not the label counts, or a negative threshold.
SegmentGraph build_segment_graph(const std::vector<Vec3>& points, const IndexLists& one_rings,
                                 const Segmentation& segmentation, int large_segment_size);

/// G_large_neighbors: for each segment, its large neighbouring segments, sorted by index.
/// For a small segment they are found by a breadth-first search through neighbouring
/// small segments, at most `search_depth` steps away; large segments get an empty list.
/// Depth 0: only the large segments adjacent to the segment itself; depth d: also those
/// adjacent to a small segment reached in d steps through small segments only.
/// `nearest_only` (the paper's reading, GraphParameters::nearest_large_neighbors): the
/// search stops at the first step that finds a large segment, so a small segment that
/// touches a large one keeps exactly its adjacent large segments, and one inside a band of
/// small segments takes the large segments nearest to it in steps (figure 14's s).
/// \throw InvalidInput if search_depth < 0 or g_all is inconsistent.
IndexLists find_large_neighbors(const SegmentGraph& g_all, int search_depth,
                                bool nearest_only = false);

}  // namespace featurelines
