// The line writers (OBJ, PLY, DXF) read back by parsers of the tests' own, the choice of
// the format by extension, and atomic writing: a failed write leaves no file.
#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/pipeline.h"
#include "featurelines/write_lines.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <OpenMesh/Core/Utils/PropertyManager.hh>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace featurelines;
using featurelines::testing::read_bytes;
using featurelines::testing::TempDir;

namespace {

/// A T (junction 0 with arms to 1, 2 and 3), a square loop 4-5-6-7 and a lone edge 8-9:
/// open chains, a junction and a closed loop, coordinates that need 9 digits.
LineMesh sample_lines(bool with_properties) {
  LineMesh mesh;
  const std::vector<Vec3> p = {
      {0, 0, 0},       {1.5f, 0, 0},   {-1, 0.1f, 0},  {0, 1.0f / 3, 2},  {5, 5, 5},
      {6, 5, 5},       {6, 6, 5.25f},  {5, 6, 5},      {-7, 1e-7f, 3e8f}, {-8, 0, 0}};
  std::vector<LineMesh::VertexHandle> v;
  for (const Vec3& q : p) v.push_back(mesh.add_vertex(q));
  for (auto [a, b] : std::vector<Edge>{{0, 1}, {0, 2}, {0, 3}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {8, 9}})
    mesh.new_edge(v[a], v[b]);
  if (with_properties) {
    auto segment = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, int>(mesh, kLineSegmentProperty);
    auto crease = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, float>(mesh, kLineCreaseAngleProperty);
    for (auto h : mesh.vertices()) {
      segment[h] = h.idx() == 9 ? -1 : 100 + h.idx();
      crease[h] = 90.0f - h.idx();
    }
  }
  return mesh;
}

std::set<Edge> edge_set(const LineMesh& mesh) {
  std::set<Edge> edges;
  for (auto e : mesh.edges()) {
    Index a = mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx();
    Index b = mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx();
    edges.insert({std::min(a, b), std::max(a, b)});
  }
  return edges;
}

struct ParsedLines {
  std::vector<Vec3> vertices;
  std::vector<std::vector<Index>> polylines;  // 0-based
};

ParsedLines parse_obj(const std::string& text) {
  ParsedLines parsed;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      Vec3 p;
      words >> p[0] >> p[1] >> p[2];
      REQUIRE(words);
      parsed.vertices.push_back(p);
    } else if (tag == "l") {
      std::vector<Index> polyline;
      long long i;
      while (words >> i) {
        REQUIRE(i >= 1);
        REQUIRE(i <= static_cast<long long>(parsed.vertices.size()));
        polyline.push_back(static_cast<Index>(i - 1));
      }
      REQUIRE(polyline.size() >= 2);
      parsed.polylines.push_back(polyline);
    } else {
      FAIL("unexpected OBJ record: " << line);
    }
  }
  return parsed;
}

/// The edges of the polylines; each edge must appear once.
std::set<Edge> polyline_edges(const std::vector<std::vector<Index>>& polylines) {
  std::set<Edge> edges;
  std::size_t count = 0;
  for (const auto& line : polylines)
    for (std::size_t i = 1; i < line.size(); ++i, ++count)
      edges.insert({std::min(line[i - 1], line[i]), std::max(line[i - 1], line[i])});
  CHECK(edges.size() == count);
  return edges;
}

struct ParsedPly {
  std::vector<std::string> vertex_properties;
  std::vector<Vec3> vertices;
  std::vector<std::int32_t> segment;
  std::vector<float> crease;
  std::vector<Edge> edges;
};

template <class T>
T take(const std::string& bytes, std::size_t& at) {
  REQUIRE(at + sizeof(T) <= bytes.size());
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof(T));  // the tests run on little-endian hosts
  at += sizeof(T);
  return value;
}

ParsedPly parse_ply(const std::string& bytes) {
  ParsedPly parsed;
  const std::size_t header_end = bytes.find("end_header\n");
  REQUIRE(header_end != std::string::npos);
  std::istringstream header(bytes.substr(0, header_end));
  std::string line, element;
  std::size_t vertex_count = 0, edge_count = 0;
  std::vector<std::string> edge_properties;
  std::getline(header, line);
  REQUIRE(line == "ply");
  std::getline(header, line);
  REQUIRE(line == "format binary_little_endian 1.0");
  while (std::getline(header, line)) {
    std::istringstream w(line);
    std::string word;
    w >> word;
    if (word == "element") {
      std::size_t count;
      w >> element >> count;
      (element == "vertex" ? vertex_count : edge_count) = count;
      REQUIRE((element == "vertex" || element == "edge"));
    } else if (word == "property") {
      std::string type, name;
      w >> type >> name;
      if (element == "vertex") {
        parsed.vertex_properties.push_back(type + " " + name);
      } else {
        edge_properties.push_back(type + " " + name);
      }
    }
  }
  REQUIRE(edge_properties == std::vector<std::string>{"int vertex1", "int vertex2"});
  std::size_t at = header_end + std::strlen("end_header\n");
  for (std::size_t i = 0; i < vertex_count; ++i) {
    Vec3 p;
    for (const std::string& property : parsed.vertex_properties) {
      if (property == "float x") p[0] = take<float>(bytes, at);
      else if (property == "float y") p[1] = take<float>(bytes, at);
      else if (property == "float z") p[2] = take<float>(bytes, at);
      else if (property == "int segment") parsed.segment.push_back(take<std::int32_t>(bytes, at));
      else if (property == "float crease_angle") parsed.crease.push_back(take<float>(bytes, at));
      else FAIL("unexpected vertex property " << property);
    }
    parsed.vertices.push_back(p);
  }
  for (std::size_t i = 0; i < edge_count; ++i) {
    const auto a = take<std::int32_t>(bytes, at), b = take<std::int32_t>(bytes, at);
    REQUIRE(a >= 0);
    REQUIRE(b >= 0);
    REQUIRE(static_cast<std::size_t>(a) < vertex_count);
    REQUIRE(static_cast<std::size_t>(b) < vertex_count);
    parsed.edges.push_back({Index(std::min(a, b)), Index(std::max(a, b))});
  }
  CHECK(at == bytes.size());
  return parsed;
}

struct DxfPolyline {
  bool closed = false;
  std::vector<Vec3> vertices;
};

/// Parses group code / value pairs; returns the POLYLINE entities of the ENTITIES section.
std::vector<DxfPolyline> parse_dxf(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::pair<int, std::string>> pairs;
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) pairs.push_back({std::stoi(code), value});
  REQUIRE(!pairs.empty());
  CHECK(pairs.back() == std::pair<int, std::string>{0, "EOF"});
  std::vector<DxfPolyline> result;
  bool in_entities = false, in_polyline = false, in_vertex = false;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [c, v] = pairs[i];
    if (c == 2 && v == "ENTITIES") in_entities = true;
    if (!in_entities) continue;
    if (c == 0) {
      in_vertex = false;
      if (v == "POLYLINE") {
        result.emplace_back();
        in_polyline = true;
      } else if (v == "VERTEX") {
        REQUIRE(in_polyline);
        result.back().vertices.emplace_back(0, 0, 0);
        in_vertex = true;
      } else if (v == "SEQEND") {
        in_polyline = false;
      } else {
        REQUIRE((v == "ENDSEC" || v == "EOF"));
      }
    } else if (in_vertex && (c == 10 || c == 20 || c == 30)) {
      result.back().vertices.back()[c / 10 - 1] = std::stof(v);
    } else if (in_polyline && !in_vertex && c == 70) {
      const int flags = std::stoi(v);
      CHECK((flags & 8) == 8);  // a 3D polyline
      result.back().closed = (flags & 1) == 1;
    } else if (in_vertex && c == 70) {
      CHECK(std::stoi(v) == 32);
    }
  }
  CHECK(!in_polyline);
  return result;
}

}  // namespace

TEST_CASE("write_lines: OBJ has one l record per polyline, every edge once") {
  const LineMesh mesh = sample_lines(false);
  std::ostringstream out;
  write_lines(out, mesh, LineFormat::obj);
  const ParsedLines parsed = parse_obj(out.str());
  REQUIRE(parsed.vertices.size() == mesh.n_vertices());
  for (auto v : mesh.vertices()) CHECK(parsed.vertices[v.idx()] == mesh.point(v));
  // The T's three arms, the square (closed: first vertex repeated) and the lone edge.
  CHECK(parsed.polylines.size() == 5);
  CHECK(polyline_edges(parsed.polylines) == edge_set(mesh));
  const auto loop = std::find_if(parsed.polylines.begin(), parsed.polylines.end(),
                                 [](const auto& l) { return l.size() == 5; });
  REQUIRE(loop != parsed.polylines.end());
  CHECK(loop->front() == loop->back());
}

TEST_CASE("write_lines: PLY has a vertex and an edge element, with the vertex data") {
  SECTION("with segment and crease angle") {
    const LineMesh mesh = sample_lines(true);
    std::ostringstream out;
    write_lines(out, mesh, LineFormat::ply);
    const ParsedPly parsed = parse_ply(out.str());
    CHECK(parsed.vertex_properties == std::vector<std::string>{"float x", "float y", "float z",
                                                               "int segment", "float crease_angle"});
    REQUIRE(parsed.vertices.size() == mesh.n_vertices());
    for (auto v : mesh.vertices()) {
      CHECK(parsed.vertices[v.idx()] == mesh.point(v));
      CHECK(parsed.segment[v.idx()] == (v.idx() == 9 ? -1 : 100 + v.idx()));
      CHECK(parsed.crease[v.idx()] == 90.0f - v.idx());
    }
    CHECK(std::set<Edge>(parsed.edges.begin(), parsed.edges.end()) == edge_set(mesh));
    CHECK(parsed.edges.size() == mesh.n_edges());
  }
  SECTION("plain mesh: positions only") {
    std::ostringstream out;
    write_lines(out, sample_lines(false), LineFormat::ply);
    CHECK(parse_ply(out.str()).vertex_properties ==
          std::vector<std::string>{"float x", "float y", "float z"});
  }
}

TEST_CASE("write_lines: DXF has one closed or open 3D POLYLINE per polyline") {
  const LineMesh mesh = sample_lines(false);
  std::ostringstream out;
  write_lines(out, mesh, LineFormat::dxf);
  const auto entities = parse_dxf(out.str());
  const auto chains = polylines(mesh);
  REQUIRE(entities.size() == chains.size());
  for (std::size_t i = 0; i < chains.size(); ++i) {
    const bool closed = chains[i].front() == chains[i].back();
    CHECK(entities[i].closed == closed);
    REQUIRE(entities[i].vertices.size() == chains[i].size() - (closed ? 1 : 0));
    for (std::size_t j = 0; j < entities[i].vertices.size(); ++j)
      CHECK(entities[i].vertices[j] ==
            mesh.point(LineMesh::VertexHandle(static_cast<int>(chains[i][j]))));
  }
}

TEST_CASE("write_lines: the extension picks the format; an unknown one is an error") {
  TempDir dir("test_write_lines");
  const LineMesh mesh = sample_lines(true);
  write_lines(dir.file("a.obj"), mesh);
  write_lines(dir.file("a.PLY"), mesh);
  write_lines(dir.file("a.dxf"), mesh);
  CHECK(parse_obj(read_bytes(dir.file("a.obj"))).polylines.size() == 5);
  CHECK(parse_ply(read_bytes(dir.file("a.PLY"))).edges.size() == mesh.n_edges());
  CHECK(parse_dxf(read_bytes(dir.file("a.dxf"))).size() == 5);
  CHECK(line_format_of_path("x/y.Dxf") == LineFormat::dxf);
  for (const std::string name : {"lines.stl", "lines", "lines.obj.gz", "dir.obj/lines"}) {
    INFO(name);
    CHECK_THROWS_WITH(write_lines(dir.file(name), mesh),
                      Catch::Contains("unknown file type") && Catch::Contains(".dxf"));
    CHECK_FALSE(fs::exists(dir.file(name)));
  }
  CHECK_THROWS_AS(line_format_from_name("stl"), InvalidInput);
  // Nothing but the three files: no temporary file is left behind.
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 3);
}

TEST_CASE("write_lines: writing is atomic, a failure leaves no file") {
  TempDir dir("test_write_lines");
  const LineMesh mesh = sample_lines(false);
  SECTION("a missing folder") {
    CHECK_THROWS_AS(write_lines(dir.file("no/such/lines.obj"), mesh), IoError);
    CHECK_FALSE(fs::exists(dir.file("no")));
  }
  SECTION("a directory as the target") {
    fs::create_directory(dir.file("d.obj"));
    CHECK_THROWS_WITH(write_lines(dir.file("d.obj"), mesh), Catch::Contains("directory"));
  }
  SECTION("replacing a file: the new content, the old mode, no temporary left") {
    const std::string path = dir.file("lines.obj");
    std::ofstream(path) << "old";
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    write_lines(path, mesh);
    CHECK(parse_obj(read_bytes(path)).vertices.size() == mesh.n_vertices());
    CHECK(fs::status(path).permissions() ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
  }
  SECTION("a symbolic link stays a link to the new content") {
    std::ofstream(dir.file("real.obj")) << "old";
    fs::create_symlink(dir.file("real.obj"), dir.file("link.obj"));
    write_lines(dir.file("link.obj"), mesh);
    CHECK(fs::is_symlink(dir.file("link.obj")));
    CHECK(parse_obj(read_bytes(dir.file("real.obj"))).vertices.size() == mesh.n_vertices());
  }
  SECTION("a full device fails with an error") {
    CHECK_THROWS_AS(write_lines("/dev/full", mesh, LineFormat::obj), IoError);
  }
}
