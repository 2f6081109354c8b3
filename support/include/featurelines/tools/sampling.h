// Test and benchmark support: triangle meshes, their sharp edges, and point clouds
// sampled on their surface (never their vertices, which crowd on the edges).
#pragma once

#include "featurelines/types.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace featurelines::tools {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 3>> triangles;
};

/// A line segment of a ground-truth sharp curve.
struct LineSegment {
  Vec3 a, b;
};

/// Reads a triangle mesh (OFF, OBJ, PLY, through OpenMesh; polygons are triangulated).
/// \throw IoError.
TriangleMesh read_triangle_mesh(const std::string& path);

double surface_area(const TriangleMesh& mesh);
/// Length of the bounding-box diagonal of the mesh vertices.
double bounding_box_diagonal(const std::vector<Vec3>& points);

/// Mesh edges whose dihedral angle (angle between the adjacent face normals) exceeds
/// `min_angle_degrees`, as segments. Edges with one face (borders) are not sharp edges.
std::vector<LineSegment> sharp_edges_by_dihedral(const TriangleMesh& mesh,
                                                 double min_angle_degrees);

/// Reads a ".fea" file (first line n, then n lines "i j" of 0-based vertex pairs) as
/// segments between the mesh's vertices. \throw IoError.
std::vector<LineSegment> read_fea(const std::string& path, const TriangleMesh& mesh);

/// `count` points uniformly by area on the surface (seeded, deterministic), plus isotropic
/// Gaussian noise of standard deviation `noise_fraction` x the bounding-box diagonal.
std::vector<Vec3> sample_surface(const TriangleMesh& mesh, std::size_t count,
                                 std::uint64_t seed, double noise_fraction = 0.0);

/// Mean sample spacing sqrt(area / count): the unit of every tolerance.
double mean_spacing(const TriangleMesh& mesh, std::size_t count);

}  // namespace featurelines::tools
