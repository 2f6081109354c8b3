// The feature lines in the formats of the tools that open them. Every writer walks the
// polylines (chains between junctions and ends, and closed loops), so a CAD program gets one
// entity per crease rather than one per edge.
#include "featurelines/write_lines.h"

#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/output_files.h"

#include "io/file_names.h"

#include <OpenMesh/Core/Utils/PropertyManager.hh>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace featurelines {
namespace {

// Shortest text that reads back as the same float: 9 significant digits, as "%.9g" but
// independent of the locale.
void append_float(std::string& out, float value) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value,
                               std::chars_format::general, 9);
  out.append(buffer, r.ptr);
}

template <class T>
void append_le(std::string& out, T value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  if (first != 1) std::reverse(bytes, bytes + sizeof(T));  // big-endian host
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

// 0-based output number of each vertex, in iteration order (skipping deleted vertices).
std::vector<std::size_t> vertex_numbers(const LineMesh& lines) {
  std::vector<std::size_t> number(lines.n_vertices(), 0);
  std::size_t next = 0;
  for (auto v : lines.vertices()) number[static_cast<std::size_t>(v.idx())] = next++;
  return number;
}

std::string obj_text(const LineMesh& lines) {
  std::string out;
  out.reserve(40 * lines.n_vertices() + 8 * lines.n_edges());
  for (auto v : lines.vertices()) {
    const Vec3& p = lines.point(v);
    out += "v ";
    append_float(out, p[0]);
    out += ' ';
    append_float(out, p[1]);
    out += ' ';
    append_float(out, p[2]);
    out += '\n';
  }
  const auto number = vertex_numbers(lines);
  for (const auto& line : polylines(lines)) {
    out += 'l';
    for (Index v : line) {
      out += ' ';
      out += std::to_string(number[v] + 1);
    }
    out += '\n';
  }
  return out;
}

// The per-vertex data the pipeline publishes on the line mesh, when present.
std::optional<OpenMesh::PropertyManager<OpenMesh::VPropHandleT<int>>> segment_property(
    const LineMesh& lines) {
  if (!OpenMesh::hasProperty<OpenMesh::VertexHandle, int>(lines, kLineSegmentProperty))
    return std::nullopt;
  return OpenMesh::getProperty<OpenMesh::VertexHandle, int>(const_cast<LineMesh&>(lines),
                                                            kLineSegmentProperty);
}

std::optional<OpenMesh::PropertyManager<OpenMesh::VPropHandleT<float>>> crease_property(
    const LineMesh& lines) {
  if (!OpenMesh::hasProperty<OpenMesh::VertexHandle, float>(lines, kLineCreaseAngleProperty))
    return std::nullopt;
  return OpenMesh::getProperty<OpenMesh::VertexHandle, float>(const_cast<LineMesh&>(lines),
                                                              kLineCreaseAngleProperty);
}

std::string ply_bytes(const LineMesh& lines) {
  const auto segment = segment_property(lines);
  const auto crease = crease_property(lines);
  std::size_t vertex_count = 0;
  for (auto v : lines.vertices()) {
    (void)v;
    ++vertex_count;
  }
  std::string out =
      "ply\nformat binary_little_endian 1.0\n"
      "comment feature lines written by featurelines: a line set (vertex and edge elements)\n"
      "element vertex " + std::to_string(vertex_count) +
      "\nproperty float x\nproperty float y\nproperty float z\n";
  if (segment) out += "property int segment\n";
  if (crease) out += "property float crease_angle\n";
  out += "element edge " + std::to_string(lines.n_edges()) +
         "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (auto v : lines.vertices()) {
    const Vec3& p = lines.point(v);
    for (int d = 0; d < 3; ++d) append_le<float>(out, p[d]);
    if (segment) append_le<std::int32_t>(out, (*segment)[v]);
    if (crease) append_le<float>(out, (*crease)[v]);
  }
  const auto number = vertex_numbers(lines);
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    append_le<std::int32_t>(
        out, static_cast<std::int32_t>(number[lines.from_vertex_handle(h).idx()]));
    append_le<std::int32_t>(
        out, static_cast<std::int32_t>(number[lines.to_vertex_handle(h).idx()]));
  }
  return out;
}

// AutoCAD R12 (AC1009) ASCII, the DXF every CAD program reads: one 3D POLYLINE entity per
// polyline on the layer FEATURE_LINES, closed (flag 1) for a loop.
std::string dxf_text(const LineMesh& lines) {
  std::string out =
      "0\nSECTION\n2\nHEADER\n9\n$ACADVER\n1\nAC1009\n0\nENDSEC\n"
      "0\nSECTION\n2\nENTITIES\n";
  auto point = [&out](const Vec3& p) {
    const char* codes[3] = {"10\n", "20\n", "30\n"};
    for (int d = 0; d < 3; ++d) {
      out += codes[d];
      append_float(out, p[d]);
      out += '\n';
    }
  };
  for (const auto& line : polylines(lines)) {
    const bool closed = line.size() > 2 && line.front() == line.back();
    const std::size_t count = closed ? line.size() - 1 : line.size();
    out += "0\nPOLYLINE\n8\nFEATURE_LINES\n66\n1\n";
    point(Vec3(0, 0, 0));
    out += closed ? "70\n9\n" : "70\n8\n";  // 8: 3D polyline, +1: closed
    for (std::size_t i = 0; i < count; ++i) {
      out += "0\nVERTEX\n8\nFEATURE_LINES\n";
      point(lines.point(LineMesh::VertexHandle(static_cast<int>(line[i]))));
      out += "70\n32\n";  // a vertex of a 3D polyline
    }
    out += "0\nSEQEND\n8\nFEATURE_LINES\n";
  }
  out += "0\nENDSEC\n0\nEOF\n";
  return out;
}

std::string line_bytes(const LineMesh& lines, LineFormat format) {
  switch (format) {
    case LineFormat::obj: return obj_text(lines);
    case LineFormat::ply: return ply_bytes(lines);
    case LineFormat::dxf: return dxf_text(lines);
  }
  throw InvalidInput("unknown line format");
}

// Writes to `path` (the temporary file); messages name `target`, the file the user gave.
void write_bytes(const std::string& path, const std::string& bytes, const std::string& target) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError("cannot open '" + target + "' for writing.");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw IoError("error while writing '" + target + "' (disk full?).");
}

}  // namespace

LineFormat line_format_from_name(const std::string& name) {
  if (name == "obj") return LineFormat::obj;
  if (name == "ply") return LineFormat::ply;
  if (name == "dxf") return LineFormat::dxf;
  throw InvalidInput("unknown line format '" + name + "' (expected obj, ply or dxf).");
}

LineFormat line_format_of_path(const std::string& path) {
  const std::string ext = detail::lower_extension(path);
  if (ext == "obj" || ext == "ply" || ext == "dxf") return line_format_from_name(ext);
  throw InvalidInput("cannot write lines to '" + path + "': unknown file type" +
                     (ext.empty() ? std::string() : " '." + ext + "'") +
                     " (expected .obj, .ply or .dxf).");
}

void write_lines(std::ostream& out, const LineMesh& lines, LineFormat format) {
  const std::string bytes = line_bytes(lines, format);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw IoError("error while writing the lines.");
}

void write_lines(const std::string& path, const LineMesh& lines, LineFormat format) {
  const std::string bytes = line_bytes(lines, format);
  OutputFiles files;
  write_bytes(files.add(path, "the lines"), bytes, path);
  files.commit();
}

void write_lines(const std::string& path, const LineMesh& lines) {
  write_lines(path, lines, line_format_of_path(path));
}

void write_lines_obj(const std::string& path, const LineMesh& lines) {
  write_lines(path, lines, LineFormat::obj);
}

}  // namespace featurelines
