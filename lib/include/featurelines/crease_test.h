// Ours (issue 11): creases, not bends. The first-order segmentation makes small segments
// wherever the normals vary, on a crease and on a smooth bend alike. The two-scale test
// tells them apart: the two sides of a candidate are fitted with planes within r and
// within 2r (r in local sample spacings). Across a crease the angle between the planes stays the
// same; across a bend of radius R it grows with the scale, about in proportion (r / R).
// The angle extrapolated to scale 0, 2 angle(r) - angle(2r), is the crease angle: the
// dihedral angle of a crease, 0 for a bend of any radius from about r / 1.5 up, the
// crease angle alone for a crease between curved patches. Scale-free: r counts rings.
#pragma once

#include "featurelines/feature_graph.h"
#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines {

struct CreaseTestParameters {
  /// The inner scale r in local sample spacings (the mean 1-ring edge at the candidate)
  /// from the candidate's centroid; the outer scale is 2r.
  double scale_spacings = 3;
  /// Each side needs at least this many points at the inner scale for a measurement.
  int min_side_points = 5;
  /// The crease angle at most the inner angle: the extrapolation to scale 0 lowers a bend's
  /// angle, and it would raise the angle where the inner fit reads more than the outer,
  /// which on a noisy smooth surface is noise (doubled) and beside a second crease within 2r
  /// is that crease. Used with k-nearest normals (bench/README.md, issue 11).
  bool cap_at_inner_angle = false;
};

/// What the test measured at one candidate.
struct CreaseMeasurement {
  /// False when a side had too few points (a border, a tiny cloud): nothing is known.
  bool measured = false;
  /// The turn angle (degrees, 0-180) between the two sides' planes within r and within 2r.
  double inner_angle_degrees = 0;
  double outer_angle_degrees = 0;
  /// 2 inner - outer, clamped to [0, 180]: the angle of the normal jump at the candidate.
  double crease_angle_degrees = 0;
  /// The distance of the seeds' centroid from the farther of the two inner planes, in local
  /// sample spacings: small on a crease; a candidate beside a crease (within r of it, not on
  /// it) measures the crease's angle too, at a distance.
  double offset_spacings = 0;
};

/// The test on one point cloud; reusable across candidates (its scratch space is sized to
/// the cloud once). Not thread-safe: one instance per thread.
class CreaseTest {
 public:
  /// `normals` unoriented unit normals, `one_rings` the 1-ring of every point (step 1).
  CreaseTest(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
             const IndexLists& one_rings, const CreaseTestParameters& parameters);
  ~CreaseTest();

  /// Measures the candidate made of the points `seeds` (a small segment: a few points
  /// across or along the crease). How: the points within 2r of the seeds' centroid are
  /// gathered breadth first over the 1-rings, their normals oriented consistently (each against its oriented neighbours);
  /// the sides are split by the direction in which these normals spread most; each side's
  /// points within r and within 2r are fitted with a least-squares plane; the turn angle
  /// between two planes is 180 degrees minus the opening angle between the half-planes from
  /// their intersection line towards each side's centroid. Deterministic.
  CreaseMeasurement measure(IndexRange seeds);

 private:
  const std::vector<Vec3>& points_;
  const std::vector<Vec3>& normals_;
  const IndexLists& one_rings_;
  CreaseTestParameters parameters_;
  std::vector<Index> slot_;  // per point: its place in the gathered list, or none
  // Scratch of measure, kept between candidates: the gathered points (index, squared
  // distance to the seeds' centroid, oriented normal) and those seen beyond the outer radius.
  struct Gathered;
  std::vector<Gathered> gathered_;
  std::vector<Index> far_;
};

/// The crease angle (degrees) at every present vertex of `graph` that is a small segment
/// (slot < segment count, segment not large), measured on the segment's points; NaN for the
/// other slots and where the test measured nothing. Indexed by graph slot. In parallel,
/// the same result for any thread count. `offsets`, if given, receives
/// CreaseMeasurement::offset_spacings the same way.
std::vector<float> measure_crease_angles(const FeatureGraph& graph, const std::vector<Vec3>& points,
                                         const FirstOrderSegmentation& step1,
                                         const std::vector<char>& segment_is_large,
                                         const CreaseTestParameters& parameters,
                                         std::vector<float>* offsets = nullptr);

/// Gives each present vertex without a crease angle (NaN: a corner made by close_gaps, a
/// segment without two measurable sides) the mean of its measured neighbours, repeated
/// outwards along the lines; 0 in a component with no measured vertex.
void fill_unmeasured_crease_angles(const FeatureGraph& graph, std::vector<float>& angles);

}  // namespace featurelines
