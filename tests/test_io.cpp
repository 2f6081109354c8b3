// Writing lines and points: round trips through the readers, exact output bytes. The
// readers' own layouts and errors: test_readers.cpp.
#include "featurelines/errors.h"
#include "featurelines/io.h"

#include <catch2/catch.hpp>

#include "test_support.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace featurelines;
using featurelines::testing::read_bytes;
using featurelines::testing::TempDir;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<Vec3> some_points() {
  // Values that need all 9 digits, a negative zero and an exponent.
  return {Vec3(0.1f, -2.5f, 3.0f), Vec3(1.0f / 3.0f, 1e-7f, -0.0f), Vec3(12345.678f, -1e6f, 7.0f),
          Vec3(-0.25f, 0.5f, 0.75f)};
}

void require_same_points(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int d = 0; d < 3; ++d) REQUIRE(a[i][d] == b[i][d]);
}

}  // namespace

TEST_CASE("io: ply round trip, with and without normals") {
  TempDir dir("test_io");
  const auto points = some_points();
  std::vector<Vec3> normals = {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0.6f, 0.8f, 0)};

  SECTION("points only") {
    const auto path = dir.file("points.ply");
    write_point_cloud_ply(path, points);
    const PointCloud cloud = read_point_cloud(path);
    require_same_points(cloud.points, points);
    CHECK(cloud.normals.empty());
  }
  SECTION("points and normals") {
    const auto path = dir.file("normals.ply");
    write_point_cloud_ply(path, points, &normals);
    const PointCloud cloud = read_point_cloud(path);
    require_same_points(cloud.points, points);
    require_same_points(cloud.normals, normals);
  }
  SECTION("exact bytes: header then little-endian floats") {
    const auto path = dir.file("one.ply");
    write_point_cloud_ply(path, {Vec3(1.0f, -2.0f, 0.5f)});
    const std::string bytes = read_bytes(path);
    const std::string header =
        "ply\nformat binary_little_endian 1.0\ncomment written by featurelines\n"
        "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    REQUIRE(bytes.size() == header.size() + 12);
    CHECK(bytes.substr(0, header.size()) == header);
    // 1.0f = 0x3f800000, -2.0f = 0xc0000000, 0.5f = 0x3f000000, least significant byte first.
    const unsigned char expected[12] = {0, 0, 0x80, 0x3f, 0, 0, 0, 0xc0, 0, 0, 0, 0x3f};
    CHECK(std::equal(expected, expected + 12,
                     reinterpret_cast<const unsigned char*>(bytes.data() + header.size())));
  }
  SECTION("coloured points read back") {
    const auto path = dir.file("colours.ply");
    write_colored_point_cloud_ply(path, points, std::vector<Rgb>(points.size(), Rgb{255, 0, 7}));
    require_same_points(read_point_cloud(path).points, points);
  }
  SECTION("size mismatch is refused") {
    std::vector<Vec3> two = {Vec3(0, 0, 1), Vec3(0, 0, 1)};
    CHECK_THROWS_AS(write_point_cloud_ply(dir.file("bad.ply"), points, &two), InvalidInput);
  }
}

TEST_CASE("io: off and obj vertices are the points, faces are ignored") {
  TempDir dir("test_io");
  SECTION("off with a face") {
    const auto path = dir.file("tri.off");
    write_text(path, "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0.5 0.25 2\n3 0 1 2\n");
    const PointCloud cloud = read_point_cloud(path);
    require_same_points(cloud.points, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
                                       Vec3(0.5f, 0.25f, 2)});
  }
  SECTION("obj of vertices only") {
    const auto path = dir.file("cloud.obj");
    write_text(path, "# a cloud\nv 1 2 3\nv -1 -2 -3.5\nv 0.125 0 1e-3\n");
    const PointCloud cloud = read_point_cloud(path);
    require_same_points(cloud.points, {Vec3(1, 2, 3), Vec3(-1, -2, -3.5f), Vec3(0.125f, 0, 1e-3f)});
  }
  SECTION("the obj writer's output reads back") {
    LineMesh lines;
    const auto points = some_points();
    for (const auto& p : points) lines.add_vertex(p);
    const auto path = dir.file("lines.obj");
    write_lines_obj(path, lines);
    require_same_points(read_point_cloud(path).points, points);
  }
  SECTION("the shared point cloud of the block") {
    const PointCloud cloud =
        read_point_cloud(std::string(FEATURELINES_DATA_DIR) + "/block_points25k_stotko.obj");
    CHECK(cloud.points.size() == 25000);
    CHECK(cloud.normals.empty());
  }
  SECTION("the shared labelled ply has normals") {
    const PointCloud cloud =
        read_point_cloud(std::string(FEATURELINES_DATA_DIR) + "/pcednet_abc0134_gt.ply");
    CHECK(cloud.points.size() == 15106);
    CHECK(cloud.normals.size() == 15106);
  }
}

TEST_CASE("io: xyz text with and without normals") {
  TempDir dir("test_io");
  SECTION("three columns, comments, blank lines, CRLF, upper-case extension") {
    const auto path = dir.file("cloud.XYZ");
    write_text(path, "# header comment\r\n1 2 3\r\n\r\n  -4.5\t5e-1 +6 # trailing comment\r\n");
    const PointCloud cloud = read_point_cloud(path);
    require_same_points(cloud.points, {Vec3(1, 2, 3), Vec3(-4.5f, 0.5f, 6)});
    CHECK(cloud.normals.empty());
  }
  SECTION("six columns give normals") {
    const auto path = dir.file("cloud.txt");
    write_text(path, "0 0 0 0 0 1\n1 0 0 1 0 0");  // no final newline
    const PointCloud cloud = read_point_cloud(path);
    require_same_points(cloud.points, {Vec3(0, 0, 0), Vec3(1, 0, 0)});
    require_same_points(cloud.normals, {Vec3(0, 0, 1), Vec3(1, 0, 0)});
  }
  SECTION("9 digits written as text read back exactly") {
    const auto points = some_points();
    LineMesh lines;
    for (const auto& p : points) lines.add_vertex(p);
    const auto obj = dir.file("lines.obj");
    write_lines_obj(obj, lines);
    // The same "v" lines with the "v " cut off form an xyz file.
    std::istringstream in(read_bytes(obj));
    std::string line, xyz;
    while (std::getline(in, line)) xyz += line.substr(2) + "\n";
    write_text(dir.file("again.xyz"), xyz);
    require_same_points(read_point_cloud(dir.file("again.xyz")).points, points);
  }
  SECTION("an empty file is an empty cloud, not an I/O error") {
    write_text(dir.file("empty.xyz"), "# nothing\n");
    CHECK(read_point_cloud(dir.file("empty.xyz")).points.empty());
  }
}

TEST_CASE("io: writing into a missing directory is an I/O error") {
  TempDir dir("test_io");
  LineMesh lines;
  CHECK_THROWS_AS(write_lines_obj(dir.file("no/such/dir/lines.obj"), lines), IoError);
  CHECK_THROWS_AS(write_point_cloud_ply(dir.file("no/such/dir/p.ply"), {}), IoError);
}

TEST_CASE("io: the obj writer's exact text for a tiny mesh: one l per polyline") {
  TempDir dir("test_io");
  LineMesh lines;
  const auto v0 = lines.add_vertex(Vec3(0, 0, 0));
  const auto v1 = lines.add_vertex(Vec3(1.5f, -2, 0.1f));
  const auto v2 = lines.add_vertex(Vec3(1e-10f, 3e8f, -0.0f));
  lines.new_edge(v0, v1);
  lines.new_edge(v1, v2);
  lines.new_edge(v2, v0);
  const auto path = dir.file("tiny.obj");
  write_lines_obj(path, lines);
  CHECK(read_bytes(path) ==
        "v 0 0 0\n"
        "v 1.5 -2 0.100000001\n"
        "v 1.00000001e-10 300000000 -0\n"
        "l 1 2 3 1\n");
  SECTION("same lines, same bytes") {
    write_lines_obj(dir.file("again.obj"), lines);
    CHECK(read_bytes(dir.file("again.obj")) == read_bytes(path));
  }
  SECTION("empty lines give an empty file") {
    write_lines_obj(dir.file("empty.obj"), LineMesh());
    CHECK(read_bytes(dir.file("empty.obj")).empty());
  }
}

TEST_CASE("io: segment_hash is splitmix64's output number id + 1, so colours are stable") {
  // Seed 0: the first outputs of Vigna's splitmix64.c.
  CHECK(segment_hash(0) == 0xE220A8397B1DCDAFull);
  CHECK(segment_hash(1) == 0x6E789E6AA1B965F4ull);
  CHECK(segment_hash(2) == 0x06C45D188009454Full);
}
