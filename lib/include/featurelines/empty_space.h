// Ours (issue 12): no line edge may cross empty space. Grow and connect and the gap
// closing measure their limits in median edge lengths of the whole graph; where the
// density varies, or across a hole or between two objects of a scan, an edge that is
// short by that measure can still jump many local sample spacings. The check runs after
// grow and connect, after the gap closing and at the end of step 7.
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <memory>
#include <vector>

namespace featurelines {

// The local spacing of each point, point_spacing(), comes from step 1 (segmentation.h).

/// Per segment: the mean point spacing of its points that have one.
std::vector<double> segment_spacing(const std::vector<double>& point_spacing,
                                    const Segmentation& segmentation);
/// The same from the 1-rings.
std::vector<double> segment_spacing(const std::vector<Vec3>& points, const IndexLists& one_rings,
                                    const Segmentation& segmentation);

/// Where the cloud has surface points: a point of space is sampled when a point with a
/// spacing (outliers set aside have none) lies within twice its own spacing. Only the
/// points near the given boxes (each a segment a-b grown by its margin) are searched, so
/// that the check costs little on a large cloud with few long edges: a probe whose
/// nearest point lies farther than the margin counts as not sampled.
class SampledSpace {
 public:
  struct Box {
    Vec3 a, b;
    double margin;
  };
  SampledSpace(const std::vector<Vec3>& points, const std::vector<double>& point_spacing,
               const std::vector<Box>& boxes);
  ~SampledSpace();
  SampledSpace(const SampledSpace&) = delete;
  SampledSpace& operator=(const SampledSpace&) = delete;

  /// Whether every point of the segment a-b, probed every `step`, is sampled (has a point
  /// within twice that point's spacing, or within `reach`).
  bool segment_is_sampled(const Vec3& a, const Vec3& b, double step, double reach = 0) const;
  /// Whether the point q has a point within `spacings` times that point's spacing.
  bool point_is_sampled(const Vec3& q, double spacings) const;

 private:
  /// Whether the point nearest to q lies within max(reach, spacings x its spacing) of it
  /// (the tree holds at least one point).
  bool within(const Vec3& q, double spacings, double reach) const;
  struct Tree;
  const std::vector<Vec3>& points_;
  const std::vector<double>& spacing_;
  std::unique_ptr<Tree> tree_;
};

/// What to do with an edge longer than `factor` local spacings (the larger spacing of its
/// two ends; a vertex that is no segment, a corner made by close_gaps, takes the largest
/// spacing of its neighbours).
struct LongEdgeParameters {
  double factor = 4.0;
  /// The edge runs over sampled surface all along: split it into pieces no longer than
  /// `factor` spacings (new vertex slots on the segment) instead of keeping it whole.
  bool split_sampled = false;
  /// An edge longer than this many 1-ring spacings of its coarser end goes even over the
  /// surface (0: none): on noisy clouds such edges are mostly false lines across a face.
  double remove_beyond = 0;
  /// A vertex that is no segment (a corner of close_gaps, where two rays meet) must itself
  /// lie within this many point spacings of the data, else its edges go: a corner is a
  /// point of the surface, while an edge may cross a gap between scan stripes (its probes
  /// allow 2). Measured: bench/README.md (issue 11, fifth round).
  double corner_within_spacings = 1.75;
};

/// Removes every long edge that crosses empty space (see SampledSpace: probed every local
/// spacing, reach `factor` / 2 1-ring spacings of its coarser end) and, when asked, splits
/// the others (new vertex slots at their positions). An edge with an end that is no
/// segment (a corner slot of close_gaps, which may lie off the data) is probed whatever
/// its length, without the reach, and goes when that end lies farther than
/// `corner_within_spacings` point spacings from the data. Returns the number of edges
/// removed.
std::size_t cut_edges_across_empty_space(FeatureGraph& graph, const std::vector<Vec3>& points,
                                         const std::vector<double>& point_spacing,
                                         const std::vector<double>& segment_spacing,
                                         const LongEdgeParameters& parameters);

}  // namespace featurelines
