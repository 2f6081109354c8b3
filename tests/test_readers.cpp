// The point-cloud readers: every layout they promise reads back the exact values, and every
// kind of bad file ends in one IoError sentence naming the file (and line) and the problem.
#include "featurelines/errors.h"
#include "featurelines/io.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace featurelines;
using featurelines::testing::TempDir;

namespace {

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

/// The message of the IoError reading `path` throws, or "" if it reads.
std::string error_of(const std::string& path, const ReadOptions& options = {}) {
  try {
    read_point_cloud(path, options);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

/// Reads `bytes` as a file named `name` in `dir`.
PointCloud read_as(const TempDir& dir, const std::string& name, const std::string& bytes,
                   const ReadOptions& options = {}) {
  write_bytes(dir.file(name), bytes);
  return read_point_cloud(dir.file(name), options);
}

std::string error_as(const TempDir& dir, const std::string& name, const std::string& bytes,
                     const ReadOptions& options = {}) {
  write_bytes(dir.file(name), bytes);
  return error_of(dir.file(name), options);
}

// A bad file's message: one line, naming the file, ending in a full stop.
void check_message(const std::string& message, const std::string& name) {
  INFO(message);
  CHECK_THAT(message, Catch::StartsWith("cannot ") && Catch::Contains("'") &&
                          Catch::Contains(name) && Catch::EndsWith("."));
  CHECK(message.find('\n') == std::string::npos);
}

const std::vector<Vec3> kPoints = {Vec3(0.1f, -2.5f, 3.0f), Vec3(1.0f / 3.0f, 1e-7f, -0.0f),
                                   Vec3(12345.678f, -1e6f, 7.0f), Vec3(-0.25f, 0.5f, 0.75f)};
const std::vector<Vec3> kNormals = {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, -1, 0),
                                    Vec3(0.6f, 0.8f, 0)};
// Small integers, exact in every PLY type (also int8 and uint8).
const std::vector<Vec3> kSmall = {Vec3(0, 1, 2), Vec3(3, 4, 5), Vec3(100, 27, 9), Vec3(7, 0, 126)};

void require_same(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int d = 0; d < 3; ++d) REQUIRE(a[i][d] == b[i][d]);
}

// ---- a PLY writer of the tests' own, for every type, order and endianness -------------

struct PlyProp {
  std::string type;  // as written in the header
  std::string name;
  bool list = false;
};

std::size_t ply_size(const std::string& type) {
  if (type == "char" || type == "int8" || type == "uchar" || type == "uint8") return 1;
  if (type == "short" || type == "int16" || type == "ushort" || type == "uint16") return 2;
  if (type == "double" || type == "float64") return 8;
  return 4;
}

void append_binary(std::string& out, const std::string& type, double v, bool big) {
  unsigned char b[8];
  const std::size_t n = ply_size(type);
  if (type == "char" || type == "int8") { const auto x = static_cast<std::int8_t>(v); std::memcpy(b, &x, 1); }
  else if (type == "uchar" || type == "uint8") { const auto x = static_cast<std::uint8_t>(v); std::memcpy(b, &x, 1); }
  else if (type == "short" || type == "int16") { const auto x = static_cast<std::int16_t>(v); std::memcpy(b, &x, 2); }
  else if (type == "ushort" || type == "uint16") { const auto x = static_cast<std::uint16_t>(v); std::memcpy(b, &x, 2); }
  else if (type == "int" || type == "int32") { const auto x = static_cast<std::int32_t>(v); std::memcpy(b, &x, 4); }
  else if (type == "uint" || type == "uint32") { const auto x = static_cast<std::uint32_t>(v); std::memcpy(b, &x, 4); }
  else if (type == "float" || type == "float32") { const auto x = static_cast<float>(v); std::memcpy(b, &x, 4); }
  else { std::memcpy(b, &v, 8); }
  // The test host is little-endian (x86-64, arm64); big-endian output reverses.
  if (big) std::reverse(b, b + n);
  out.append(reinterpret_cast<const char*>(b), n);
}

std::string number_text(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

/// A PLY of `points` (and normals): each vertex record holds the properties `props`, whose
/// names x y z nx ny nz get the coordinates and normals, every other scalar 7 and every
/// list the two items 1 2. `before` is an element written before the vertices (a face
/// with a list, or nothing).
std::string make_ply(const std::string& format, const std::vector<PlyProp>& props,
                     const std::vector<Vec3>& points, const std::vector<Vec3>* normals = nullptr,
                     bool face_before = false, bool face_after = false) {
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  std::string out = "ply\nformat " + format + " 1.0\ncomment made by test_readers\n";
  if (face_before) out += "element face 2\nproperty list uchar int vertex_indices\n";
  out += "element vertex " + std::to_string(points.size()) + "\n";
  for (const PlyProp& p : props)
    out += p.list ? "property list uchar " + p.type + " " + p.name + "\n"
                  : "property " + p.type + " " + p.name + "\n";
  if (face_after) out += "element edge 1\nproperty list uchar int vertex_indices\n";
  out += "end_header\n";
  auto face = [&](int a, int b, int c) {
    if (ascii) {
      out += "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
    } else {
      append_binary(out, "uchar", 3, big);
      for (int v : {a, b, c}) append_binary(out, "int", v, big);
    }
  };
  if (face_before) {
    face(0, 1, 2);
    face(1, 2, 3);
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::string line;
    for (const PlyProp& p : props) {
      std::vector<double> values;
      if (p.list) {
        values = {2, 1, 2};
      } else {
        double v = 7;
        static const char* const names[6] = {"x", "y", "z", "nx", "ny", "nz"};
        for (int f = 0; f < 6; ++f)
          if (p.name == names[f]) v = f < 3 ? points[i][f] : (*normals)[i][f - 3];
        values = {v};
      }
      for (std::size_t k = 0; k < values.size(); ++k) {
        const std::string& type = p.list && k == 0 ? std::string("uchar") : p.type;
        if (ascii) line += (line.empty() ? "" : " ") + number_text(values[k]);
        else append_binary(out, type, values[k], big);
      }
    }
    if (ascii) out += line + "\n";
  }
  if (face_after) face(0, 1, 2);
  return out;
}

std::vector<PlyProp> xyz(const std::string& type) {
  return {{type, "x"}, {type, "y"}, {type, "z"}};
}

// ---- a LAS writer of the tests' own (ASPRS LAS 1.4 R15 layout) -----------------------------

template <class T>
void put(std::string& bytes, std::size_t at, T value) {
  std::memcpy(&bytes[at], &value, sizeof(T));
}

/// LAS 1.`minor` with point format `format`, records of `record_length` bytes (at least the
/// format's), one VLR of 60 bytes, scale 0.001 / 0.01 / 0.5, offset 1000 / -20 / 0.25.
std::string make_las(int minor, int format, int record_length,
                     const std::vector<std::array<std::int32_t, 3>>& xyz_int) {
  const std::size_t header = minor >= 4 ? 375 : minor == 3 ? 235 : 227;
  const std::size_t vlr = 54 + 6;
  std::string bytes(header + vlr, '\0');
  std::memcpy(&bytes[0], "LASF", 4);
  bytes[24] = 1;
  bytes[25] = static_cast<char>(minor);
  std::memcpy(&bytes[26], "test_readers", 12);
  put<std::uint16_t>(bytes, 94, static_cast<std::uint16_t>(header));
  put<std::uint32_t>(bytes, 96, static_cast<std::uint32_t>(header + vlr));
  put<std::uint32_t>(bytes, 100, 1);
  bytes[104] = static_cast<char>(format);
  put<std::uint16_t>(bytes, 105, static_cast<std::uint16_t>(record_length));
  const auto n = static_cast<std::uint32_t>(xyz_int.size());
  put<std::uint32_t>(bytes, 107, format >= 6 ? 0 : n);  // 1.4: legacy count 0 for 6-10
  const double scale[3] = {0.001, 0.01, 0.5}, offset[3] = {1000, -20, 0.25};
  for (int d = 0; d < 3; ++d) {
    put<double>(bytes, 131 + 8 * d, scale[d]);
    put<double>(bytes, 155 + 8 * d, offset[d]);
  }
  if (minor >= 4) put<std::uint64_t>(bytes, 247, n);
  // The VLR: reserved, user id, record id, length after header (6), description, payload.
  std::memcpy(&bytes[header + 2], "test", 4);
  put<std::uint16_t>(bytes, header + 18, 7);
  put<std::uint16_t>(bytes, header + 20, 6);
  for (const auto& p : xyz_int) {
    std::string record(static_cast<std::size_t>(record_length), '\x55');
    for (int d = 0; d < 3; ++d) put<std::int32_t>(record, 4 * static_cast<std::size_t>(d), p[d]);
    bytes += record;
  }
  return bytes;
}

const std::vector<std::array<std::int32_t, 3>> kLasInt = {
    {0, 0, 0}, {1234, -5, 3}, {-2000000, 100000, -7}, {2147483647, -2147483647, 1}};

std::vector<Vec3> las_expected() {
  std::vector<Vec3> out;
  for (const auto& p : kLasInt)
    out.emplace_back(static_cast<float>(p[0] * 0.001 + 1000), static_cast<float>(p[1] * 0.01 - 20),
                     static_cast<float>(p[2] * 0.5 + 0.25));
  return out;
}

}  // namespace

TEST_CASE("readers: PLY, every layout, type and order reads the exact values") {
  TempDir dir("test_readers");
  const char* const formats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
  SECTION("all eight types, both names each") {
    for (const char* format : formats)
      for (const char* type : {"char", "int8", "uchar", "uint8", "short", "int16", "ushort",
                               "uint16", "int", "int32", "uint", "uint32", "float", "float32",
                               "double", "float64"}) {
        INFO(format << " " << type);
        const PointCloud cloud = read_as(dir, "t.ply", make_ply(format, xyz(type), kSmall));
        require_same(cloud.points, kSmall);
        CHECK(cloud.normals.empty());
      }
  }
  SECTION("floats and doubles keep every digit, normals with them") {
    for (const char* format : formats)
      for (const char* type : {"float", "double"}) {
        INFO(format << " " << type);
        auto props = xyz(type);
        for (const char* n : {"nx", "ny", "nz"}) props.push_back({type, n});
        const PointCloud cloud = read_as(dir, "n.ply", make_ply(format, props, kPoints, &kNormals));
        require_same(cloud.points, kPoints);
        require_same(cloud.normals, kNormals);
        CHECK_THAT(cloud.description, Catch::Contains("PLY") && Catch::Contains("4 vertices") &&
                                          Catch::Contains("normals"));
      }
  }
  SECTION("any order, other properties and lists between, elements before and after") {
    const std::vector<PlyProp> props = {{"uchar", "red"},  {"float", "nz"},   {"double", "z"},
                                        {"int", "idx", true}, {"float", "x"}, {"float", "nx"},
                                        {"short", "quality"}, {"float", "ny"}, {"double", "y"},
                                        {"float32", "extra", true}};
    for (const char* format : formats)
      for (bool before : {false, true})
        for (bool after : {false, true}) {
          INFO(format << " face before " << before << " after " << after);
          const PointCloud cloud =
              read_as(dir, "o.ply", make_ply(format, props, kPoints, &kNormals, before, after));
          require_same(cloud.points, kPoints);
          require_same(cloud.normals, kNormals);
          CHECK_THAT(cloud.description, Catch::Contains("not used: red idx quality extra"));
          if (before) CHECK_THAT(cloud.description, Catch::Contains("face (2)"));
          if (after) CHECK_THAT(cloud.description, Catch::Contains("edge (1)"));
        }
  }
  SECTION("only some of nx ny nz: no normals") {
    auto props = xyz("float");
    props.push_back({"float", "nx"});
    const PointCloud cloud = read_as(dir, "p.ply", make_ply("ascii", props, kPoints, &kNormals));
    require_same(cloud.points, kPoints);
    CHECK(cloud.normals.empty());
  }
  SECTION("CRLF header and lines, blank lines, no final newline") {
    const std::string text =
        "ply\r\nformat ascii 1.0\r\nelement vertex 2\r\nproperty float x\r\nproperty float y\r\n"
        "property float z\r\nend_header\r\n1 2 3\r\n\r\n4 5 6";
    require_same(read_as(dir, "crlf.ply", text).points, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
  }
  SECTION("no vertices at all is an empty cloud") {
    CHECK(read_as(dir, "e.ply", make_ply("binary_little_endian", xyz("float"), {})).points.empty());
  }
  SECTION("the shared labelled ply has normals") {
    const PointCloud cloud =
        read_point_cloud(std::string(FEATURELINES_DATA_DIR) + "/pcednet_abc0134_gt.ply");
    CHECK(cloud.points.size() == 15106);
    CHECK(cloud.normals.size() == 15106);
  }
}

TEST_CASE("readers: bad PLY files name the file and the problem") {
  TempDir dir("test_readers");
  const std::string good = make_ply("binary_little_endian", xyz("float"), kPoints);
  const std::string good_ascii = make_ply("ascii", xyz("float"), kPoints);
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 4\n";
  const std::string tail = "property float x\nproperty float y\nproperty float z\nend_header\n";
  const std::string body = good.substr(good.find("end_header\n") + 11);
  struct Case {
    const char* what;
    std::string bytes;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"not a ply", "plyx\n", "first line is not 'ply'"},
      {"empty file", "", "first line is not 'ply'"},
      {"no format", "ply\nelement vertex 0\n" + tail, "no 'format' line"},
      {"unknown format", "ply\nformat binary 1.0\n", "unknown format 'binary'"},
      {"unknown version", "ply\nformat ascii 2.0\n", "unknown PLY version '2.0'"},
      {"no end_header", head + "property float x\n", "no 'end_header'"},
      {"cut inside a keyword", "ply\nformat ascii 1.0\nelem", "unknown header keyword 'elem'"},
      {"typo in a keyword", head + "prperty float x\n" + tail, "unknown header keyword 'prperty'"},
      {"property before element", "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
       "before any 'element'"},
      {"unknown type", head + "property float128 x\n" + tail, "unknown property type 'float128'"},
      {"float list count", head + "property list float int i\n" + tail, "must be an integer type"},
      {"x twice", head + "property float x\n" + tail + body, "'x' appears twice"},
      {"no z", head + "property float x\nproperty float y\nend_header\n" + body,
       "no property 'z'"},
      {"x a list", "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\n"
                   "property float y\nproperty float z\nend_header\n",
       "'x' is a list"},
      {"no vertex element", "ply\nformat ascii 1.0\nelement face 0\nend_header\n",
       "no 'vertex' element"},
      {"count a word", "ply\nformat binary_little_endian 1.0\nelement vertex abc\n" + tail,
       "is 'abc', not a non-negative integer"},
      {"count negative", "ply\nformat binary_little_endian 1.0\nelement vertex -1\n" + tail,
       "is '-1', not a non-negative integer"},
      {"count 2^64", "ply\nformat ascii 1.0\nelement vertex 18446744073709551616\n" + tail,
       "not a non-negative integer"},
      {"count beyond the file", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\n" +
                                    tail + body,
       "more than the 48 bytes after it can hold"},
      {"count beyond 32 bits", "ply\nformat binary_big_endian 1.0\nelement vertex 1000000000000\n" +
                                   tail,
       "more than the 4294967295"},
      {"face count beyond the file",
       "ply\nformat binary_little_endian 1.0\nelement face 99999999\nproperty list uchar int v\n"
       "element vertex 4\n" + tail + body,
       "records of element 'face'"},
      {"empty element with a count", "ply\nformat ascii 1.0\nelement junk 5\nelement vertex 0\n" + tail,
       "'junk' has no properties"},
      {"binary truncated", good.substr(0, good.size() - 5), "is truncated"},
      {"binary one record more", head + tail + body + body.substr(0, 12),
       "bytes after the 4 vertices"},
      {"ascii truncated", good_ascii.substr(0, good_ascii.rfind('\n', good_ascii.size() - 2) + 1),
       "after 3 of the 4 vertices"},
      {"ascii one line more", good_ascii + "1 2 3\n", "more data after the 4 vertices"},
      {"ascii nan", "ply\nformat ascii 1.0\nelement vertex 1\n" + tail + "1 nan 3\n",
       "line 8: 'nan' is not a finite number"},
      {"ascii -inf", "ply\nformat ascii 1.0\nelement vertex 1\n" + tail + "1 2 -inf\n",
       "'-inf' is not a finite number"},
      {"ascii decimal comma", "ply\nformat ascii 1.0\nelement vertex 1\n" + tail + "1,5 2 3\n",
       "expected a number, found '1,5'"},
      {"ascii 1e39", "ply\nformat ascii 1.0\nelement vertex 1\n" + tail + "1e39 2 3\n",
       "beyond the range of a float"},
      {"ascii missing value", "ply\nformat ascii 1.0\nelement vertex 1\n" + tail + "1 2          \n",
       "line 8: expected a value for each of the 3 vertex properties, found 2"},
      {"ascii extra value", "ply\nformat ascii 1.0\nelement vertex 1\n" + tail + "1 2 3 4\n",
       "line 8: expected 3 values, found 4"},
      {"ascii list too long", "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar int i\n" +
                                  tail + "9 1 2 3\n",
       "declares 9 items"},
      {"binary nan", head + tail + std::string("\0\0\xc0\x7f", 4) + body.substr(4),
       "point 1 has a coordinate that is not a finite number"},
      {"binary double beyond float",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
       "property double y\nproperty double z\nend_header\n" +
           std::string("\0\0\0\0\0\0\xf0\x7f", 8) + std::string(16, '\0'),
       "not a finite number"},
      {"binary list longer than the file",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty list int int i\n" + tail +
           std::string("\xff\xff\xff\x0f", 4) + std::string(12, '\0'),
       "more than the file holds"},
      {"binary negative list length",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty list char int i\n" + tail +
           std::string("\xff", 1) + std::string(12, '\0'),
       "negative length"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::string message = error_as(dir, "bad.ply", c.bytes);
    CHECK_THAT(message, Catch::Contains(c.expected));
    check_message(message, "bad.ply");
  }
  SECTION("a header of more than 1 MiB") {
    std::string big = "ply\nformat ascii 1.0\n";
    while (big.size() < (std::size_t(1) << 20) + 100) big += "comment " + std::string(70, 'c') + "\n";
    CHECK_THAT(error_as(dir, "big.ply", big + "end_header\n"), Catch::Contains("longer than 1 MiB"));
  }
  SECTION("a line of more than 1 MiB") {
    CHECK_THAT(error_as(dir, "long.ply", "ply\nformat ascii 1.0\ncomment " +
                                             std::string((std::size_t(1) << 20) + 10, 'c')),
               Catch::Contains("longer than 1 MiB"));
  }
}

TEST_CASE("readers: OFF vertices, its variants, faces not read") {
  TempDir dir("test_readers");
  SECTION("plain, comments, counts on the keyword line") {
    require_same(read_as(dir, "a.off", "OFF\n# c\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0.5 0.25 2\n3 0 1 2\n")
                     .points,
                 {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.5f, 0.25f, 2)});
    const PointCloud cloud = read_as(dir, "b.off", "OFF 2 0\n1 2 3 # x\n\n4 5 6\n");
    require_same(cloud.points, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
    CHECK_THAT(cloud.description, Catch::Contains("OFF: 2 vertices"));
  }
  SECTION("faces are not parsed: a huge valence, garbage or a negative index are skipped") {
    const PointCloud cloud =
        read_as(dir, "f.off", "OFF\n3 3 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n3 -7 x 2\nzz\n");
    CHECK(cloud.points.size() == 3);
    CHECK_THAT(cloud.description, Catch::Contains("3 faces not read"));
  }
  SECTION("NOFF gives normals, COFF colours are skipped, STOFF texture coordinates too") {
    const PointCloud n = read_as(dir, "n.off", "NOFF\n2 0 0\n1 2 3 0 0 1\n4 5 6 0.6 0.8 0\n");
    require_same(n.points, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
    require_same(n.normals, {Vec3(0, 0, 1), Vec3(0.6f, 0.8f, 0)});
    const PointCloud c = read_as(dir, "c.off", "COFF\n2 0 0\n1 2 3 255 0 0 255\n4 5 6 0 255 0\n");
    require_same(c.points, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
    CHECK(c.normals.empty());
    const PointCloud cn = read_as(dir, "cn.off", "CNOFF\n1 0 0\n1 2 3 0 1 0 9 9 9\n");
    require_same(cn.normals, {Vec3(0, 1, 0)});
    const PointCloud st = read_as(dir, "st.off", "STOFF\n1 0 0\n1 2 3 0.5 0.5\n");
    require_same(st.points, {Vec3(1, 2, 3)});
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "it is empty"},
      {"PLY\n", "not an OFF file"},
      {"4OFF\n1 0 0\n1 2 3 1\n", "not supported"},
      {"OFF BINARY\n", "binary OFF is not supported"},
      {"OFF\n", "ends before the line of vertex, face and edge counts"},
      {"OFF\n3\n", "expected the counts"},
      {"OFF\n-1 0 0\n", "vertex count '-1'"},
      {"OFF\n40 -3 0\n", "face count '-3'"},
      {"OFF\n1 0 x\n", "edge count 'x'"},
      {"OFF\n1000000000 0 0\n1 2 3\n", "more than the"},
      {"OFF\n3 0 0\n0 0 0\n1 0 0\n", "truncated"},
      {"OFF\n3 0 0\n0 0 0\n1 0 0\n\n\n\n\n\n\n", "after 2 of the 3 vertices"},
      {"OFF\n3 0 0\n0 0                   \n", "line 3: a vertex line of this OFF file needs 3 values, found 2"},
      {"OFF\n2 0 0\n0 0 0 1\n1 1 1\n", "found 4 values"},
      {"OFF\n1 0 0\n0 nan 0\n", "line 3: 'nan' is not a finite number"},
      {"OFF\n1 0 0\n0 1,5 0\n", "found '1,5'"},
      {"NOFF\n1 0 0\n0 0 0\n", "needs 6 values, found 3"},
  };
  for (const auto& [bytes, expected] : cases) {
    INFO(bytes);
    const std::string message = error_as(dir, "bad.off", bytes);
    CHECK_THAT(message, Catch::Contains(expected));
    check_message(message, "bad.off");
  }
}

TEST_CASE("readers: OBJ v lines only, every token checked, faces not read") {
  TempDir dir("test_readers");
  SECTION("v lines with w or colours, other lines skipped") {
    const PointCloud cloud = read_as(dir, "a.obj",
                                     "# c\nmtllib x.mtl\nv 1 2 3\nv -1 -2 -3.5 1\n  v 0.125 0 1e-3 "
                                     "1 0 0\nvt 0 1\ng part\nf 1/1 2/1 3/1\nf 1 99 -5\nl 1 2\n");
    require_same(cloud.points, {Vec3(1, 2, 3), Vec3(-1, -2, -3.5f), Vec3(0.125f, 0, 1e-3f)});
    CHECK(cloud.normals.empty());
    CHECK_THAT(cloud.description, Catch::Contains("3 vertices") && Catch::Contains("2 faces"));
  }
  SECTION("one vn per v and no faces: normals (a point cloud as MeshLab saves it)") {
    const PointCloud cloud = read_as(dir, "n.obj", "vn 0 0 1\nv 1 2 3\nvn 0.6 0.8 0\nv 4 5 6\n");
    require_same(cloud.normals, {Vec3(0, 0, 1), Vec3(0.6f, 0.8f, 0)});
  }
  SECTION("vn with faces belong to corners: no normals") {
    const PointCloud cloud = read_as(dir, "c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
                                                   "vn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n");
    CHECK(cloud.points.size() == 3);
    CHECK(cloud.normals.empty());
  }
  SECTION("faces without vertices and out of range indices do not matter") {
    CHECK(read_as(dir, "e.obj", "vn 0 0 1\nf 1//1 2//1 3//1\n").points.empty());
    CHECK(read_as(dir, "o.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 9//1\n")
              .points.size() == 3);
  }
  for (const char* token : {"nan", "inf", "-inf", "1e39", "1e400", "0x1p3", "--5", "1,5", "abc"}) {
    INFO(token);
    const std::string message =
        error_as(dir, "bad.obj", std::string("v 0 0 0\nv 1 ") + token + " 0\n");
    CHECK_THAT(message, Catch::Contains("line 2") && Catch::Contains(token));
    check_message(message, "bad.obj");
  }
  for (const char* line : {"v 1 2\n", "v 1 2 3 4 5\n", "v\n", "vn 1 2\n"}) {
    INFO(line);
    CHECK_THAT(error_as(dir, "bad.obj", line), Catch::Contains("line 1") && Catch::Contains("found"));
  }
}

TEST_CASE("readers: text layouts are detected, never a column taken as normals unless unit") {
  TempDir dir("test_readers");
  SECTION("x y z with comments, blank lines, CRLF, upper-case extension") {
    const PointCloud cloud =
        read_as(dir, "c.XYZ", "# header comment\r\n1 2 3\r\n\r\n  -4.5\t5e-1 +6 # trailing\r\n");
    require_same(cloud.points, {Vec3(1, 2, 3), Vec3(-4.5f, 0.5f, 6)});
    CHECK(cloud.normals.empty());
    CHECK_THAT(cloud.description, Catch::Contains("2 points") && Catch::Contains("x y z"));
  }
  SECTION("six columns, unit length: normals") {
    const PointCloud cloud = read_as(dir, "n.txt", "0 0 0 0 0 1\n1 0 0 0.577 0.577 0.577");
    require_same(cloud.normals, {Vec3(0, 0, 1), Vec3(0.577f, 0.577f, 0.577f)});
    CHECK_THAT(cloud.description, Catch::Contains("normals in columns 4-6"));
  }
  SECTION("x y z r g b: colours, not normals") {
    const PointCloud cloud = read_as(dir, "rgb.xyz", "0 0 0 0 0 1\n1 0 0 255 128 0\n");
    require_same(cloud.points, {Vec3(0, 0, 0), Vec3(1, 0, 0)});
    CHECK(cloud.normals.empty());
    CHECK_THAT(cloud.description, Catch::Contains("not unit length") || Catch::Contains("no normals"));
  }
  SECTION("x y z intensity") {
    const PointCloud cloud = read_as(dir, "i.xyz", "1 2 3 0.5\n4 5 6 0.25\n");
    require_same(cloud.points, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
    CHECK_THAT(cloud.description, Catch::Contains("intensity"));
  }
  SECTION("x y z r g b nx ny nz (CloudCompare's order): normals in columns 7-9") {
    const PointCloud cloud = read_as(dir, "c9.txt", "1 2 3 10 20 30 0 0 1\n4 5 6 40 50 60 1 0 0\n");
    require_same(cloud.normals, {Vec3(0, 0, 1), Vec3(1, 0, 0)});
  }
  SECTION(".pts: count line, x y z intensity r g b, blocks") {
    const PointCloud cloud =
        read_as(dir, "s.pts", "2\n1 2 3 -1200 255 0 0\n4 5 6 300 0 255 0\n1\n7 8 9 0 1 2 3\n");
    require_same(cloud.points, {Vec3(1, 2, 3), Vec3(4, 5, 6), Vec3(7, 8, 9)});
    CHECK(cloud.normals.empty());
    CHECK_THAT(cloud.description, Catch::Contains("PTS") && Catch::Contains("2 blocks"));
    CHECK_THAT(error_as(dir, "bad.pts", "3\n1 2 3\n4 5 6\n"),
               Catch::Contains("line 1 announces 3 points but 2 follow"));
  }
  SECTION("csv: comma or semicolon, header naming the columns in any order") {
    const PointCloud a = read_as(dir, "a.csv", "x,y,z\n1,2,3\n4, 5 ,6\n");
    require_same(a.points, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
    const PointCloud b = read_as(dir, "b.csv", "intensity;Z;nx;ny;nz;Y;X\n9;3;0;0;1;2;1\n");
    require_same(b.points, {Vec3(1, 2, 3)});
    require_same(b.normals, {Vec3(0, 0, 1)});
    CHECK_THAT(b.description, Catch::Contains("header") && Catch::Contains("';'"));
    const PointCloud c = read_as(dir, "c.csv", "1;2;3\n");
    require_same(c.points, {Vec3(1, 2, 3)});
    const PointCloud cc = read_as(dir, "cc.txt", "//X Y Z R G B\n1 2 3 0 0 1\n");
    CHECK(cc.normals.empty());
    require_same(cc.points, {Vec3(1, 2, 3)});
  }
  SECTION("commas in .xyz and .txt when a line is one word") {
    const PointCloud cloud = read_as(dir, "k.txt", "x,y,z,nx,ny,nz\n1,2,3,0,0,1\n");
    require_same(cloud.points, {Vec3(1, 2, 3)});
    require_same(cloud.normals, {Vec3(0, 0, 1)});
    require_same(read_as(dir, "k.xyz", "1,2,3\n4,5,6\n").points, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
  }
  SECTION("columns chosen by the caller") {
    ReadOptions options;
    options.text_columns = "nx ny nz x y z";
    const PointCloud cloud = read_as(dir, "o.xyz", "0 0 1 1 2 3\n", options);
    require_same(cloud.points, {Vec3(1, 2, 3)});
    require_same(cloud.normals, {Vec3(0, 0, 1)});
    options.text_columns = "x,y,z,-,-,-";
    CHECK(read_as(dir, "o.xyz", "1 2 3 0 0 1\n", options).normals.empty());
    options.text_columns = "x y z nx ny nz";
    CHECK_THAT(error_as(dir, "o.xyz", "1 2 3 255 0 0\n", options),
               Catch::Contains("not unit length"));
    CHECK_THAT(error_as(dir, "o.xyz", "1 2 3\n", options),
               Catch::Contains("3 values, but 6 columns are as chosen"));
    options.text_columns = "x y";
    CHECK_THROWS_AS(read_as(dir, "o.xyz", "1 2 3\n", options), InvalidInput);
  }
  SECTION("an empty file is an empty cloud") {
    CHECK(read_as(dir, "e.xyz", "# nothing\n").points.empty());
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"1 2 3\n4 five 6\n", "line 2: expected a number, found 'five'"},
      {"1 2 3\n\n# c\n1 2\n", "line 4: 2 values, but the earlier lines have 3"},
      {"1 2\n", "line 1: expected 3 numbers (x y z) or more, found 2"},
      {"1 2 3 0 0 1\n1 2 3\n", "line 2"},
      {"1 2 3x\n", "found '3x'"},
      {"1 2 nan\n", "'nan' is not a finite number"},
      {"1 inf 3\n", "'inf' is not a finite number"},
      {"1 2 1e39\n", "beyond the range of a float"},
      {"1,5 2 3\n", "found '1,5'"},
      {"foo bar baz\n1 2 3\n", "line 1: expected numbers, or a header line"},
      {"7\n1 2 3\n", "found 1"},
  };
  for (const auto& [bytes, expected] : cases) {
    INFO(bytes);
    const std::string message = error_as(dir, "bad.xyz", bytes);
    CHECK_THAT(message, Catch::Contains(expected));
    check_message(message, "bad.xyz");
  }
  CHECK_THAT(error_as(dir, "bad.csv", "x,y,z\n1,,3\n"), Catch::Contains("line 2"));
}

TEST_CASE("readers: LAS 1.2-1.4, point formats 0-10, scale and offset applied") {
  TempDir dir("test_readers");
  const int min_length[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  for (int minor = 2; minor <= 4; ++minor)
    for (int format = 0; format <= 10; ++format) {
      if (format >= 6 && minor < 4) continue;          // formats 6-10 came with LAS 1.4
      if (format >= 4 && format <= 5 && minor < 3) continue;  // 4-5 with LAS 1.3
      for (int extra : {0, 3}) {
        INFO("LAS 1." << minor << " format " << format << " extra bytes " << extra);
        const PointCloud cloud =
            read_as(dir, "p.las", make_las(minor, format, min_length[format] + extra, kLasInt));
        require_same(cloud.points, las_expected());
        CHECK(cloud.normals.empty());
        CHECK_THAT(cloud.description,
                   Catch::Contains("LAS 1." + std::to_string(minor)) &&
                       Catch::Contains("point format " + std::to_string(format)) &&
                       Catch::Contains("4 points"));
      }
    }
  const std::string good = make_las(4, 6, 30, kLasInt);
  std::string laz = make_las(2, 3, 34, kLasInt);
  laz[104] = static_cast<char>(3 | 0x80);
  std::string short_record = good;
  put<std::uint16_t>(short_record, 105, 29);
  std::string too_many = good;
  put<std::uint64_t>(too_many, 247, 1000000000000ull);
  std::string zero_scale = good;
  put<double>(zero_scale, 139, 0.0);
  std::string v15 = good;
  v15[25] = 5;
  std::string format11 = good;
  format11[104] = 11;
  std::string offset_inside = good;
  put<std::uint32_t>(offset_inside, 96, 100);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"LASX" + good.substr(4), "not a LAS file"},
      {good.substr(0, 100), "ends inside the LAS header"},
      {good.substr(0, good.size() - 1), "truncated"},
      {good.substr(0, 300), "ends inside the LAS header"},
      {good.substr(0, good.size() - 40), "more than the file"},
      {laz, "compressed LAS (LAZ)"},
      {short_record, "shorter than the 30 bytes of point format 6"},
      {too_many, "1000000000000 points"},
      {zero_scale, "y scale or offset is zero"},
      {v15, "version 1.5 is not supported"},
      {format11, "unknown LAS point data record format 11"},
      {offset_inside, "lies inside the header"},
  };
  for (const auto& [bytes, expected] : cases) {
    INFO(expected);
    const std::string message = error_as(dir, "bad.las", bytes);
    CHECK_THAT(message, Catch::Contains(expected));
    check_message(message, "bad.las");
  }
  SECTION("LAZ and E57 are refused with a way to convert them") {
    CHECK_THAT(error_as(dir, "scan.laz", good), Catch::Contains("las2las") &&
                                                    Catch::Contains("pdal translate"));
    CHECK_THAT(error_as(dir, "scan.e57", "ASTM-E57"), Catch::Contains("E57 is not supported"));
  }
  SECTION("far from the origin, the description warns of float precision") {
    std::string far = good;
    put<double>(far, 155, 4.0e6);
    CHECK_THAT(read_as(dir, "far.las", far).description, Catch::Contains("coarser than"));
  }
}

TEST_CASE("readers: only regular files are read") {
  TempDir dir("test_readers");
  SECTION("missing file, each reader") {
    for (const char* name : {"nothing.ply", "nothing.off", "nothing.obj", "nothing.xyz",
                             "nothing.pts", "nothing.csv", "nothing.las"}) {
      const std::string message = error_of(dir.file(name));
      CHECK_THAT(message, Catch::Contains(name) && Catch::Contains("cannot open"));
    }
  }
  SECTION("a directory") {
    fs::create_directories(dir.file("folder.ply"));
    CHECK_THAT(error_of(dir.file("folder.ply")), Catch::Contains("it is a directory"));
  }
  SECTION("a FIFO is refused at once, not waited on") {
    REQUIRE(::mkfifo(dir.file("pipe.ply").c_str(), 0600) == 0);
    CHECK_THAT(error_of(dir.file("pipe.ply")), Catch::Contains("not a regular file"));
  }
  SECTION("/dev/zero behind a link is refused, not read forever") {
    fs::create_symlink("/dev/zero", dir.file("zero.xyz"));
    CHECK_THAT(error_of(dir.file("zero.xyz")), Catch::Contains("not a regular file"));
  }
  SECTION("unknown extension") {
    write_bytes(dir.file("cloud.stl"), "solid x\n");
    CHECK_THAT(error_of(dir.file("cloud.stl")), Catch::Contains("unknown file type 'stl'"));
    write_bytes(dir.file("noextension"), "1 2 3\n");
    CHECK_THAT(error_of(dir.file("noextension")), Catch::Contains("unknown file type"));
  }
}

TEST_CASE("readers: the fuzzers' seeds and finds read or fail cleanly") {
  // tests/data/fuzz/<reader>/: seeds and any input a fuzzer once failed on, kept so the
  // fix stays without clang. Seeds ("seed_*") must read; the others must fail or read.
  const fs::path root = fs::path(FEATURELINES_SOURCE_DIR) / "tests" / "data" / "fuzz";
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    const std::string path = entry.path().string();
    INFO(path);
    // A kept find is named after its reader's directory; read it with that reader.
    std::string copy = path;
    const std::string reader = entry.path().parent_path().filename().string();
    const std::string ext = reader == "text" ? ".xyz" : "." + reader;
    const std::string own = entry.path().extension().string();
    const bool text_ext = own == ".xyz" || own == ".txt" || own == ".pts" || own == ".csv";
    if (own != ext && !(reader == "text" && text_ext)) {
      copy = (fs::temp_directory_path() /
              ("featurelines_fuzz_" + std::to_string(::getpid()) + ext)).string();
      fs::copy_file(path, copy, fs::copy_options::overwrite_existing);
    }
    try {
      const PointCloud cloud = read_point_cloud(copy);
      for (const Vec3& p : cloud.points)
        for (int d = 0; d < 3; ++d) REQUIRE(std::isfinite(p[d]));
      CHECK(!cloud.description.empty());
    } catch (const IoError& e) {
      CHECK(entry.path().filename().string().rfind("seed_", 0) != 0);
      check_message(e.what(), fs::path(copy).filename().string());
    }
    if (copy != path) fs::remove(copy);
  }
  CHECK(files >= 10);
}

TEST_CASE("readers: the program says what it read; --columns chooses the text columns") {
  TempDir dir("test_readers");
  // A tilted plane of 600 points with its exact unit normal in columns 4-6.
  std::string text;
  featurelines::testing::Random random(3);
  const double n[3] = {-0.2 / std::sqrt(1.05), -0.1 / std::sqrt(1.05), 1 / std::sqrt(1.05)};
  for (int i = 0; i < 600; ++i) {
    const double x = random.uniform(), y = random.uniform();
    text += number_text(x) + " " + number_text(y) + " " + number_text(0.2 * x + 0.1 * y) + " " +
            number_text(n[0]) + " " + number_text(n[1]) + " " + number_text(n[2]) + "\n";
  }
  write_bytes(dir.file("plane.xyz"), text);
  auto run = [&](const std::string& arguments, std::string& out) {
    const std::string command = "timeout 120 '" + std::string(FEATURELINES_PROGRAM) + "' '" +
                                dir.file("plane.xyz") + "' -o '" + dir.file("l.obj") + "' " +
                                arguments + " > '" + dir.file("out.txt") + "' 2>/dev/null";
    const int status = std::system(command.c_str());
    out = featurelines::testing::read_bytes(dir.file("out.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  std::string out;
  CHECK(run("--normals input", out) == 0);
  CHECK_THAT(out, Catch::Contains("read '") && Catch::Contains("600 points") &&
                      Catch::Contains("normals in columns 4-6"));
  CHECK(run("--columns 'x y z - - -' --normals input", out) == 1);  // no normals now
  CHECK_THAT(out, Catch::Contains("not used: - - -"));
  CHECK(run("--columns 'x,y,z,nx,ny,nz'", out) == 0);
  CHECK_THAT(out, Catch::Contains("as chosen") && Catch::Contains("taken as normals"));
}
