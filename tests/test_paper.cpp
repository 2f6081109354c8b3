// The --paper preset (issue 14): the paper's Table 1 on its own model, the rocker arm, and
// the preset in the command line (explicit flags override it wherever they stand).
#include "test_support.h"

#include "featurelines/parameter_table.h"
#include "featurelines/parameters.h"
#include "featurelines/pipeline.h"
#include "featurelines/segment_graph.h"
#include "featurelines/tools/paper_tables.h"
#include "featurelines/tools/sampling.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

using namespace featurelines;
using namespace featurelines::tools;
using featurelines::testing::read_bytes;
using featurelines::testing::run_program;
using featurelines::testing::TempDir;

namespace {
// The sampling of bench/results/paper_tables.md (bench/paper_tables.cpp).
constexpr std::uint64_t kPaperSeed = 2005;
}  // namespace

TEST_CASE("paper: --paper reproduces Table 1 on the rocker arm within the stated tolerance") {
  const std::string path = FEATURELINES_DATA_DIR "/rocker_arm_ajacobson.obj";
  if (!std::filesystem::exists(path)) {
    WARN("skipped: " << path << " is missing (../shared/data)");
    return;
  }
  const PaperRow& paper = paper_row("rocker arm");
  const auto cloud = sample_surface(read_triangle_mesh(path), paper.points, kPaperSeed);
  const PaperRow ours = table_row("rocker arm", extract_feature_lines(cloud, paper_parameters()).report);
  const auto& names = table1_column_names();
  for (std::size_t i = 0; i < kTable1Columns; ++i) {
    INFO(names[i] << ": ours " << ours.edges[i] << " edges, " << ours.vertices[i]
                  << " vertices; paper " << paper.edges[i] << ", " << paper.vertices[i]);
    CHECK(std::abs(relative_difference(double(ours.edges[i]), double(paper.edges[i]))) <=
          kPaperTolerance);
    CHECK(std::abs(relative_difference(double(ours.vertices[i]), double(paper.vertices[i]))) <=
          kPaperTolerance);
    if (i == 0) continue;
    // The proportions: what each step keeps of the graph before it.
    const double our_ratio = double(ours.edges[i]) / double(ours.edges[i - 1]);
    const double paper_ratio = double(paper.edges[i]) / double(paper.edges[i - 1]);
    INFO("edge ratio to the column before: ours " << our_ratio << ", paper " << paper_ratio);
    CHECK(std::abs(relative_difference(our_ratio, paper_ratio)) <= kPaperTolerance);
    const double our_vratio = double(ours.vertices[i]) / double(ours.vertices[i - 1]);
    const double paper_vratio = double(paper.vertices[i]) / double(paper.vertices[i - 1]);
    INFO("vertex ratio: ours " << our_vratio << ", paper " << paper_vratio);
    CHECK(std::abs(relative_difference(our_vratio, paper_vratio)) <= kPaperTolerance);
  }
}

TEST_CASE("paper: the preset is the paper's method and leaves the defaults alone") {
  const Parameters p = paper_parameters();
  validate(p);
  CHECK(p.segmentation.normals == NormalEstimation::one_ring_pca);
  CHECK_FALSE(p.segmentation.peel_crease_boundaries);
  CHECK_FALSE(p.segmentation.remove_outliers);
  CHECK_FALSE(p.segmentation.adapt_to_scan_lines);
  CHECK_FALSE(p.polish.enabled);
  CHECK(p.graph.nearest_large_neighbors);
  CHECK(p.graph.plain_mean_segment_size);
  CHECK(p.graph.max_new_edge_factor == 0);
  CHECK(p.graph.long_branch == 5);
  const Parameters defaults;
  CHECK_FALSE(defaults.graph.nearest_large_neighbors);
  CHECK_FALSE(defaults.graph.plain_mean_segment_size);
}

TEST_CASE("paper: nearest large neighbours follow figure 14") {
  // 0, 1 large; 2 touches 0 and small 3; 3 touches only small ones (2, 4); 4 touches 1.
  // All within 2 steps: 3 finds both. Nearest only: 2 keeps its own 0 (not 1 through 3, 4),
  // 3 (like s of figure 14) finds 0 and 1 through its small neighbours.
  SegmentGraph g;
  g.size = {100, 100, 2, 2, 2};
  g.is_large = {1, 1, 0, 0, 0};
  g.representative_point.assign(5, Vec3(0, 0, 0));
  for (int i = 0; i < 5; ++i) g.representative_point[std::size_t(i)] = Vec3(float(i), 0, 0);
  const std::vector<std::vector<Index>> adjacency = {{2}, {4}, {0, 3}, {2, 4}, {1, 3}};
  for (const auto& list : adjacency) g.neighbors.append(list.begin(), list.end());
  const auto list = [](const IndexLists& l, Index v) {
    return std::vector<Index>(l[v].begin(), l[v].end());
  };
  const IndexLists all = find_large_neighbors(g, 2, false);
  const IndexLists nearest = find_large_neighbors(g, 20, true);
  CHECK(list(all, 2) == std::vector<Index>{0, 1});
  CHECK(list(nearest, 2) == std::vector<Index>{0});
  CHECK(list(nearest, 3) == std::vector<Index>{0, 1});
  CHECK(list(nearest, 4) == std::vector<Index>{1});
  CHECK(list(nearest, 0).empty());
}

TEST_CASE("paper: --paper in the program, flags before or after it still count") {
  TempDir dir("test_paper");
  const std::string cube = "'" FEATURELINES_SAMPLES_DIR "/cube.ply'";
  const auto json_of = [&](const std::string& flags) {
    const auto run = run_program(dir, cube + " " + flags + " --report-json r.json -q");
    REQUIRE(run.exit_code == 0);
    return read_bytes(dir.file("r.json"));
  };
  const std::string paper = json_of("--paper");
  CHECK_THAT(paper, Catch::Contains("\"segmentation.normals\": \"one_ring\"") &&
                        Catch::Contains("\"graph.nearest_large_neighbors\": true") &&
                        Catch::Contains("\"polish.enabled\": false"));
  for (const std::string flags : {"--paper --polish --alpha 10", "--polish --alpha 10 --paper"}) {
    INFO(flags);
    const std::string json = json_of(flags);
    CHECK_THAT(json, Catch::Contains("\"polish.enabled\": true") &&
                         Catch::Contains("\"segmentation.alpha_degrees\": 10") &&
                         Catch::Contains("\"graph.nearest_large_neighbors\": true"));
  }
  // The lines of --paper are those of the library's preset.
  REQUIRE(run_program(dir, cube + " --paper -o a.obj -q").exit_code == 0);
  REQUIRE(run_program(dir, cube + " --no-peel --no-remove-outliers --no-adapt-to-scan-lines "
                                  "--normals one_ring --plain-mean-size "
                                  "--nearest-large-neighbors --large-neighbor-depth 20 "
                                  "--max-new-edge-factor 0 --no-polish -o b.obj -q")
              .exit_code == 0);
  CHECK(read_bytes(dir.file("a.obj")) == read_bytes(dir.file("b.obj")));
  CHECK(run_program(dir, cube + " --paper=1 -o c.obj").exit_code == 2);
}
