// Point-cloud input (by extension, through the readers in readers/) and output of points
// (the lines are written by write_lines.cpp).
#include "featurelines/io.h"

#include "featurelines/errors.h"

#include "io/file_names.h"

#include "io/readers/readers.h"

#include "internal/splitmix64.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace featurelines {
namespace {

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError("cannot open '" + path + "' for writing.");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw IoError("error while writing '" + path + "'.");
}

bool host_is_little_endian() {
  const std::uint32_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void append_float_le(std::string& out, float value, bool swap) {
  unsigned char bytes[4];
  std::memcpy(bytes, &value, 4);
  if (swap) {
    std::swap(bytes[0], bytes[3]);
    std::swap(bytes[1], bytes[2]);
  }
  out.append(reinterpret_cast<const char*>(bytes), 4);
}

std::string ply_header(std::size_t count, bool with_normals, bool with_colors) {
  std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment written by featurelines\n"
      "element vertex " + std::to_string(count) +
      "\nproperty float x\nproperty float y\nproperty float z\n";
  if (with_normals) header += "property float nx\nproperty float ny\nproperty float nz\n";
  if (with_colors)
    header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "end_header\n";
  return header;
}

}  // namespace

PointCloud read_point_cloud(const std::string& path, const ReadOptions& options) {
  const std::string ext = detail::lower_extension(path);
  // Refused before the file is opened: formats that need a library bookworm lacks.
  if (ext == "laz")
    throw IoError("cannot read '" + path + "': it is compressed LAS (LAZ), which featurelines "
                  "cannot read; convert it to uncompressed LAS first, e.g. 'las2las -i IN.laz "
                  "-o OUT.las' or 'pdal translate IN.laz OUT.las'.");
  if (ext == "e57")
    throw IoError("cannot read '" + path + "': E57 is not supported; convert it to PLY or LAS "
                  "first, e.g. 'pdal translate IN.e57 OUT.las' or with CloudCompare.");
  using detail::TextFlavour;
  PointCloud (*reader)(detail::Input&) = nullptr;
  if (ext == "ply") reader = detail::read_ply;
  else if (ext == "off") reader = detail::read_off;
  else if (ext == "obj") reader = detail::read_obj;
  else if (ext == "las") reader = detail::read_las;
  else if (ext != "xyz" && ext != "txt" && ext != "pts" && ext != "csv") {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw IoError("cannot read '" + path + "': it is a directory, not a file.");
    throw IoError("cannot read '" + path + "': unknown file type '" + ext +
                  "' (expected .ply, .off, .obj, .xyz, .txt, .pts, .csv or .las).");
  }
  detail::Input in(path);
  if (reader) return reader(in);
  const TextFlavour flavour =
      ext == "pts" ? TextFlavour::kPts : ext == "csv" ? TextFlavour::kCsv : TextFlavour::kXyz;
  return detail::read_text(in, flavour, options.text_columns);
}

void write_point_cloud_ply(const std::string& path, const std::vector<Vec3>& points,
                           const std::vector<Vec3>* normals) {
  if (normals && normals->size() != points.size())
    throw InvalidInput("write_point_cloud_ply: " + std::to_string(normals->size()) +
                       " normals for " + std::to_string(points.size()) + " points.");
  const bool swap = !host_is_little_endian();
  std::string out = ply_header(points.size(), normals != nullptr, false);
  out.reserve(out.size() + points.size() * (normals ? 24 : 12));
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int d = 0; d < 3; ++d) append_float_le(out, points[i][d], swap);
    if (normals)
      for (int d = 0; d < 3; ++d) append_float_le(out, (*normals)[i][d], swap);
  }
  write_file(path, out);
}

std::uint64_t segment_hash(Index segment) {
  return detail::splitmix64_mix((std::uint64_t(segment) + 1) * detail::kSplitMixGamma);
}

void write_colored_point_cloud_ply(const std::string& path, const std::vector<Vec3>& points,
                                   const std::vector<Rgb>& colors) {
  if (colors.size() != points.size())
    throw InvalidInput("write_colored_point_cloud_ply: " + std::to_string(colors.size()) +
                       " colours for " + std::to_string(points.size()) + " points.");
  const bool swap = !host_is_little_endian();
  std::string out = ply_header(points.size(), false, true);
  out.reserve(out.size() + points.size() * 15);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int d = 0; d < 3; ++d) append_float_le(out, points[i][d], swap);
    out.append(reinterpret_cast<const char*>(colors[i].data()), 3);
  }
  write_file(path, out);
}

}  // namespace featurelines
