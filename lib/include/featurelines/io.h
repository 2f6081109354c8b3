// Reading point clouds and writing feature lines.
#pragma once

#include "featurelines/pipeline.h"
#include "featurelines/types.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace featurelines {

/// A point cloud read from a file.
struct PointCloud {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;  ///< empty when the file has none
};

/// Reads the vertices of a PLY, OFF or OBJ file (through OpenMesh; faces are ignored) or a
/// plain text file of "x y z [nx ny nz]" lines (.xyz, .txt).
/// \throw IoError if the file is missing, unreadable, malformed or of an unknown type.
PointCloud read_point_cloud(const std::string& path);

/// Writes the lines as OBJ: "v x y z" lines (9 significant digits, so floats read back
/// exactly), then one "l i j k ..." line (1-based) per polyline of polylines(); the same as
/// write_lines(path, lines, LineFormat::obj) (write_lines.h, which has PLY and DXF too).
/// \throw IoError if the file cannot be written.
void write_lines_obj(const std::string& path, const LineMesh& lines);

/// Writes points (and normals if given) as a binary little-endian PLY: float x y z, and
/// float nx ny nz with normals.
/// \throw IoError if the file cannot be written; InvalidInput if the sizes differ.
void write_point_cloud_ply(const std::string& path, const std::vector<Vec3>& points,
                           const std::vector<Vec3>* normals = nullptr);

/// An 8-bit colour, red green blue.
using Rgb = std::array<std::uint8_t, 3>;

/// Writes points with a colour each (float x y z, uchar red green blue) as a binary
/// little-endian PLY, e.g. the segmentation for a picture.
/// \throw IoError if the file cannot be written; InvalidInput if the sizes differ.
void write_colored_point_cloud_ply(const std::string& path, const std::vector<Vec3>& points,
                                   const std::vector<Rgb>& colors);

}  // namespace featurelines
