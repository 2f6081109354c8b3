// Reading point clouds and writing feature lines.
#pragma once

#include "featurelines/mesh.h"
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
  /// What was read, for the user: the format, the count and which columns or properties
  /// became the coordinates and normals, e.g. "binary little-endian PLY: 2000 vertices,
  /// x y z (float32) with normals nx ny nz (float32)".
  std::string description;
};

/// Choices for the readers; the defaults detect everything.
struct ReadOptions {
  /// Text files only (.xyz .txt .pts .csv): the meaning of each column, separated by
  /// spaces or commas, e.g. "x y z nx ny nz" or "x y z intensity r g b". x, y and z are
  /// required; nx ny nz are taken as normals (and must be unit length); any other name,
  /// or "-", is a column that is read, checked and ignored. Empty: detect the layout from
  /// a header line or from the values.
  std::string text_columns;
};

/// Reads the points (and normals, where the file has them) of a regular file, by its
/// extension:
/// - .ply: ASCII, binary little- or big-endian; the "vertex" element's x y z (and nx ny nz)
///   of any scalar type; other properties, lists and elements are skipped;
/// - .off (also NOFF, COFF, STOFF): the vertices, faces are not read;
/// - .obj: the "v" lines (and "vn" lines when there is one per "v" and no face);
/// - .xyz .txt .pts .csv: text, one point per line, columns detected (x y z; x y z nx ny nz
///   when those three are unit length; x y z intensity; x y z r g b; ...), a header line
///   naming the columns, .pts count lines, csv with ',' or ';', '#' comments;
/// - .las: LAS 1.0-1.4, point data record formats 0-10, scale and offset applied.
/// Compressed LAZ and E57 are refused with a hint how to convert them.
/// \throw IoError, one sentence naming the file (and line) and what is wrong, if the file is
/// missing or not a regular file, of an unknown type, malformed, truncated, declares more
/// than it holds, or has a coordinate that is not a finite float.
PointCloud read_point_cloud(const std::string& path, const ReadOptions& options = ReadOptions{});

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

/// A hash of a segment id, for colouring a picture of the segmentation: splitmix64's output
/// number segment + 1 from the seed 0, so that neighbouring ids (often neighbouring
/// segments) get unrelated colours, the same on every platform. The program's
/// --segments-ply and the MeshLab filter map it each to their own palette.
std::uint64_t segment_hash(Index segment);

/// Writes points with a colour each (float x y z, uchar red green blue) as a binary
/// little-endian PLY, e.g. the segmentation for a picture.
/// \throw IoError if the file cannot be written; InvalidInput if the sizes differ.
void write_colored_point_cloud_ply(const std::string& path, const std::vector<Vec3>& points,
                                   const std::vector<Rgb>& colors);

}  // namespace featurelines
