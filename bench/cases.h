// The cases of the quality benchmark: what is sampled, what the truth is, and the clouds.
// Bench-only code: it builds on the project's tools (shapes, sampling, scoring) and adds
// what only the benchmark needs (closed-loop truth, given point clouds, labelled points).
#pragma once

#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"
#include "featurelines/types.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace featurelines::bench {

/// One benchmark case: a surface (or a given cloud) and its ground truth.
struct Case {
  std::string name;         ///< short id used on the command line (--cases)
  std::string description;  ///< where it comes from and what its truth is
  /// The set the case belongs to: "prismatic" (the original suite: planes and cylinders),
  /// "curved" (creases between curved patches, fillets that must get no line) or "smooth"
  /// (no crease at all: scored by the total line length / bounding-box diagonal).
  std::string set = "prismatic";
  /// The surface that is sampled. Empty (no triangles) when the cloud is given.
  tools::TriangleMesh mesh;
  /// A given point cloud (block_points25k, pcednet): used as it is, never resampled.
  std::vector<Vec3> given_points;
  /// Segment truth (sharp curves). Empty when the truth is labelled points.
  std::vector<tools::LineSegment> truth;
  /// Point truth: the labelled sharp points (pcednet). Scored by bench/scoring.h.
  std::vector<Vec3> truth_points;
  /// True closed loops (first point repeated at the end): the boundary loops of the
  /// patches the truth cuts the surface into (see closed_loops_of_patches).
  std::vector<std::vector<Vec3>> closed_loops;
  /// Surface area used for the spacing sqrt(area / N): the mesh's, or for a cloud without
  /// a mesh an estimate from the points (estimate_area).
  double area = 0;
  /// Sample sizes at which the case is run (noise levels apply to each).
  std::vector<std::size_t> sizes;
  /// Sizes run only without noise (the 5k / 100k variants).
  std::vector<std::size_t> clean_only_sizes;
  /// Free-text notes for the report (e.g. the bounding-box check of a given cloud).
  std::string notes;
};

/// A point cloud made from a case, at one size and one noise level.
struct Cloud {
  std::size_t case_index = 0;
  std::size_t size = 0;     ///< number of points
  double noise = 0;         ///< standard deviation / bounding-box diagonal
  bool main_suite = true;   ///< false for the extra sizes (5k / 100k)
  std::vector<Vec3> points;
  double spacing = 0;       ///< sqrt(area / N)
  double tau = 0;           ///< 2 x spacing
};

/// Names of all cases in their fixed order (shapes first, then the data models; then the
/// curved set and the smooth controls).
std::vector<std::string> all_case_names();

/// Builds the named cases (all when `names` is empty). `data_dir` holds the shared models.
/// \throw std::runtime_error on an unknown name or a model that does not load.
std::vector<Case> make_cases(const std::vector<std::string>& names,
                             const std::string& data_dir, std::size_t default_size);

/// Samples (or, for a given cloud, perturbs) the cloud of `c` at `size` points and `noise`.
/// Deterministic: the seed is derived from the case name, the size and the noise level.
Cloud make_cloud(const Case& c, std::size_t case_index, std::size_t size, double noise,
                 bool main_suite);

/// Boundary loops of the patches the truth cuts a triangle mesh into: faces are joined
/// across every edge that is not on the truth; each patch's boundary edges that lie on
/// the truth are chained into cycles; the cycles that close are returned. For a cube these
/// are the 6 face squares; a sharp edge that ends inside a patch closes no loop.
/// A mesh edge is "on the truth" when both endpoints and its midpoint are within `eps`
/// of a truth segment.
std::vector<std::vector<Vec3>> closed_loops_of_patches(
    const tools::TriangleMesh& mesh, const std::vector<tools::LineSegment>& truth,
    double eps);

/// Surface area of a point cloud without a mesh: N x the mean of pi r_k^2 / k, with r_k
/// the distance to the k-th nearest neighbour (for uniform sampling of density rho,
/// pi r_k^2 rho is about k). Used only when there is no mesh.
double estimate_area(const std::vector<Vec3>& points, int k = 16);

/// Reads the "v x y z" lines of an OBJ file (faces ignored). \throw std::runtime_error.
std::vector<Vec3> read_obj_vertices(const std::string& path);

/// Reads a PLY point cloud with per-point colours; returns the points and, in `labelled`,
/// those whose colour is (red, green, blue). \throw std::runtime_error.
std::vector<Vec3> read_ply_labelled(const std::string& path, int red, int green, int blue,
                                    std::vector<Vec3>& labelled);

}  // namespace featurelines::bench
