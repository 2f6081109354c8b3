// Writing the feature lines for the tools users open them in: OBJ (one polyline per "l"
// record), PLY (a vertex and an edge element, the line-set layout of Open3D and
// CloudCompare) and DXF (R12 3D polylines, for CAD programs). Files are written to a
// temporary file beside the target and renamed into place, so a failed write never leaves
// a truncated file (output_files.h).
#pragma once

#include "featurelines/pipeline.h"

#include <ostream>
#include <string>

namespace featurelines {

enum class LineFormat {
  obj,  ///< "v x y z" per vertex, one "l i j k ..." per polyline (see polylines())
  ply,  ///< binary little-endian: element vertex (float x y z [int segment] [float
        ///< crease_angle]) and element edge (int vertex1 vertex2)
  dxf,  ///< AutoCAD R12 ASCII: one POLYLINE (3D, closed flag for loops) per polyline
};

/// The format named by a path's extension (.obj, .ply, .dxf; any case).
/// \throw InvalidInput for any other extension, naming the ones known.
LineFormat line_format_of_path(const std::string& path);

/// The format named by "obj", "ply" or "dxf". \throw InvalidInput otherwise.
LineFormat line_format_from_name(const std::string& name);

/// Writes the lines to a stream (e.g. std::cout). The vertices are numbered in iteration
/// order; the polylines are those of polylines(). The PLY vertex element carries the
/// properties "segment" and "crease_angle" when the mesh has the named vertex properties
/// kLineSegmentProperty / kLineCreaseAngleProperty (pipeline.h). Deterministic.
/// \throw IoError if the stream fails.
void write_lines(std::ostream& out, const LineMesh& lines, LineFormat format);

/// Writes the lines to a file in the format of its extension, atomically: to a temporary
/// file beside the target, renamed over it on success, removed on failure.
/// \throw InvalidInput for an unknown extension; IoError if the file cannot be written.
void write_lines(const std::string& path, const LineMesh& lines);

/// The same, in the given format whatever the extension.
void write_lines(const std::string& path, const LineMesh& lines, LineFormat format);

}  // namespace featurelines
