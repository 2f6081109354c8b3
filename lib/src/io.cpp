// Point-cloud input (OpenMesh formats and plain text) and output of points (the lines are
// written by write_lines.cpp).
#include "featurelines/io.h"

#include "featurelines/errors.h"

#include "large_buffers.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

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

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open '" + path + "' for reading.");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError("error while reading '" + path + "'.");
  return buffer.str();
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// "x y z" or "x y z nx ny nz" per line; '#' starts a comment. std::from_chars, because
// strtod follows the C locale and a host application may have changed it.
PointCloud read_xyz(const std::string& path) {
  const std::string text = read_whole_file(path);
  PointCloud cloud;
  int columns_seen = 0;  // 3 or 6 once the first data line is read
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line_number;
    const char* p = text.data() + pos;
    const char* line_end = text.data() + end;
    if (const void* hash = std::memchr(p, '#', static_cast<std::size_t>(line_end - p)))
      line_end = static_cast<const char*>(hash);
    pos = end + 1;

    double values[7];
    int count = 0;
    while (true) {
      while (p < line_end && is_space(*p)) ++p;
      if (p == line_end) break;
      if (count == 6) {
        count = 7;  // too many numbers: reported below
        break;
      }
      if (*p == '+') ++p;  // from_chars does not take a leading '+'
      const auto parsed = std::from_chars(p, line_end, values[count]);
      if (parsed.ec != std::errc() || (parsed.ptr < line_end && !is_space(*parsed.ptr))) {
        const char* word_end = p;
        while (word_end < line_end && !is_space(*word_end)) ++word_end;
        throw IoError("'" + path + "' line " + std::to_string(line_number) +
                      ": expected a number, found '" + std::string(p, word_end) + "'.");
      }
      p = parsed.ptr;
      ++count;
    }
    if (count == 0) continue;  // blank or comment line
    if (count != 3 && count != 6)
      throw IoError("'" + path + "' line " + std::to_string(line_number) +
                    ": expected 3 numbers (x y z) or 6 (x y z nx ny nz), found " +
                    (count == 7 ? std::string("more than 6") : std::to_string(count)) + ".");
    if (columns_seen == 0) columns_seen = count;
    if (count != columns_seen)
      throw IoError("'" + path + "' line " + std::to_string(line_number) + ": " +
                    std::to_string(count) + " numbers, but the earlier lines have " +
                    std::to_string(columns_seen) + ".");
    cloud.points.emplace_back(static_cast<float>(values[0]), static_cast<float>(values[1]),
                              static_cast<float>(values[2]));
    if (count == 6)
      cloud.normals.emplace_back(static_cast<float>(values[3]), static_cast<float>(values[4]),
                                 static_cast<float>(values[5]));
  }
  return cloud;
}

// The vertex count an OFF or PLY header declares, or -1 when it cannot tell (binary OFF,
// OBJ). OpenMesh's readers accept a truncated file and return fewer vertices, or fill the
// missing ones with garbage; comparing the count catches the first case.
long long declared_vertex_count(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  std::string word;
  auto next_word = [&]() -> bool {
    while (in >> word) {
      if (word[0] != '#') return true;
      std::getline(in, word);  // a comment runs to the end of the line
    }
    return false;
  };
  if (ext == "off") {
    if (!next_word() || word.size() < 3 || word.compare(word.size() - 3, 3, "OFF") != 0)
      return -1;
    if (word.find('n') != std::string::npos && !next_word()) return -1;  // nOFF: dimension
    if (!next_word() || word == "BINARY") return -1;
    try {
      return std::stoll(word);
    } catch (const std::exception&) {
      return -1;
    }
  }
  if (ext == "ply") {
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("end_header", 0) == 0) break;
      std::istringstream fields(line);
      std::string keyword, element;
      long long count = -1;
      if (fields >> keyword >> element >> count && keyword == "element" && element == "vertex")
        return count;
    }
  }
  return -1;
}

bool host_is_little_endian();

// A fast path for the common case, a binary little-endian PLY whose first element is the
// vertices with scalar properties only: the whole vertex block is read at once and the
// coordinates (and nx ny nz if all three are there) are converted in one pass. Returns
// false, having read nothing into `cloud`, for anything else (ASCII, big-endian, a list
// property, a truncated file...), which OpenMesh then reads as before.
bool read_binary_ply_fast(const std::string& path, PointCloud& cloud) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string line;
  if (!std::getline(in, line) || line != "ply") return false;
  bool little_endian = false;
  long long count = -1;
  bool in_vertex = false, vertex_done = false;
  struct Property {
    std::size_t offset;
    int type;  // 0 int8, 1 uint8, 2 int16, 3 uint16, 4 int32, 5 uint32, 6 float32, 7 float64
  };
  static const char* const kNames[][2] = {{"char", "int8"},   {"uchar", "uint8"},
                                          {"short", "int16"}, {"ushort", "uint16"},
                                          {"int", "int32"},   {"uint", "uint32"},
                                          {"float", "float32"}, {"double", "float64"}};
  static const std::size_t kSizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  std::size_t stride = 0;
  Property field[6];  // x y z nx ny nz
  bool has[6] = {false, false, false, false, false, false};
  static const char* const kFields[] = {"x", "y", "z", "nx", "ny", "nz"};
  while (true) {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') return false;  // unusual: leave it to OpenMesh
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
    if (keyword == "format") {
      std::string format, version;
      words >> format >> version;
      little_endian = format == "binary_little_endian";
      if (!little_endian) return false;
    } else if (keyword == "element") {
      std::string name;
      words >> name;
      if (in_vertex) vertex_done = true;
      if (name == "vertex" && count < 0 && !vertex_done) {
        if (!(words >> count) || count < 0) return false;
        in_vertex = true;
      } else if (count < 0) {
        return false;  // another element before the vertices
      } else {
        in_vertex = false;
      }
    } else if (keyword == "property") {
      if (!in_vertex) continue;  // properties of later elements do not matter
      std::string type, name;
      words >> type >> name;
      int t = -1;
      for (int j = 0; j < 8; ++j)
        if (type == kNames[j][0] || type == kNames[j][1]) t = j;
      if (t < 0) return false;  // a list, or an unknown type
      for (int f = 0; f < 6; ++f)
        if (name == kFields[f]) {
          if (has[f]) return false;
          has[f] = true;
          field[f] = {stride, t};
        }
      stride += kSizes[t];
    } else {
      return false;
    }
  }
  if (!little_endian || count < 0 || !has[0] || !has[1] || !has[2] || !host_is_little_endian())
    return false;
  const bool normals = has[3] && has[4] && has[5];
  const std::size_t n = static_cast<std::size_t>(count);
  std::vector<char> block = detail::large_vector<char>(n * stride);
  in.read(block.data(), static_cast<std::streamsize>(block.size()));
  if (static_cast<std::size_t>(in.gcount()) != block.size()) return false;  // truncated
  auto value = [&](const char* record, const Property& p) -> float {
    const char* at = record + p.offset;
    switch (p.type) {
      case 0: { std::int8_t v; std::memcpy(&v, at, 1); return static_cast<float>(v); }
      case 1: { std::uint8_t v; std::memcpy(&v, at, 1); return static_cast<float>(v); }
      case 2: { std::int16_t v; std::memcpy(&v, at, 2); return static_cast<float>(v); }
      case 3: { std::uint16_t v; std::memcpy(&v, at, 2); return static_cast<float>(v); }
      case 4: { std::int32_t v; std::memcpy(&v, at, 4); return static_cast<float>(v); }
      case 5: { std::uint32_t v; std::memcpy(&v, at, 4); return static_cast<float>(v); }
      case 6: { float v; std::memcpy(&v, at, 4); return v; }
      default: { double v; std::memcpy(&v, at, 8); return static_cast<float>(v); }
    }
  };
  detail::reserve_large(cloud.points, n);
  cloud.points.resize(n);
  if (normals) {
    detail::reserve_large(cloud.normals, n);
    cloud.normals.resize(n);
  }
  const bool plain_xyz = field[0].type == 6 && field[1].type == 6 && field[2].type == 6 &&
                         field[1].offset == field[0].offset + 4 &&
                         field[2].offset == field[0].offset + 8;
  for (std::size_t i = 0; i < n; ++i) {
    const char* record = block.data() + i * stride;
    if (plain_xyz) {
      std::memcpy(cloud.points[i].data(), record + field[0].offset, 12);
    } else {
      for (int d = 0; d < 3; ++d) cloud.points[i][d] = value(record, field[d]);
    }
    if (normals)
      for (int d = 0; d < 3; ++d) cloud.normals[i][d] = value(record, field[3 + d]);
  }
  return true;
}

PointCloud read_with_openmesh(const std::string& path, const std::string& ext) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw IoError("cannot open '" + path + "' for reading.");
  }
  PointCloudMesh mesh;
  mesh.request_vertex_normals();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal;
  // OpenMesh may also print its own diagnostic to std::cerr; ours names the file.
  if (!OpenMesh::IO::read_mesh(mesh, path, options))
    throw IoError("cannot read '" + path +
                  "': the file is malformed or not a point cloud OpenMesh can read.");
  const long long declared = declared_vertex_count(path, ext);
  if (declared >= 0 && static_cast<long long>(mesh.n_vertices()) < declared)
    throw IoError("cannot read '" + path + "': its header declares " + std::to_string(declared) +
                  " vertices but only " + std::to_string(mesh.n_vertices()) +
                  " could be read (the file is truncated or malformed).");
  PointCloud cloud;
  cloud.points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) cloud.points.push_back(mesh.point(v));
  if (options.check(OpenMesh::IO::Options::VertexNormal)) {
    cloud.normals.reserve(mesh.n_vertices());
    for (auto v : mesh.vertices()) cloud.normals.push_back(mesh.normal(v));
  }
  return cloud;
}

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

PointCloud read_point_cloud(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read '" + path + "': it is a directory, not a file.");
  const std::string ext = lower_extension(path);
  if (ext == "xyz" || ext == "txt") return read_xyz(path);
  if (ext == "ply") {
    PointCloud cloud;
    if (read_binary_ply_fast(path, cloud)) return cloud;
  }
  if (ext == "ply" || ext == "off" || ext == "obj") return read_with_openmesh(path, ext);
  throw IoError("cannot read '" + path + "': unknown file type '" + ext +
                "' (expected .ply, .off, .obj, .xyz or .txt).");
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
