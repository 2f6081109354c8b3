// Test and benchmark support: the seed paper's Tables 1 and 2 (Demarsin et al. 2005, section
// 4), and the same columns of one of our runs, so that the benchmark
// (bench/paper_tables.cpp, bench/results/paper_tables.md) and the test of the --paper
// preset (tests/test_paper.cpp) compare against one copy of the paper's numbers.
#pragma once

#include "featurelines/pipeline.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace featurelines::tools {

/// The seven graphs of Table 1, in its order: G_all, G_large_neighbors, G_pruned_mst,
/// G_pruned_branches, G_grown^1, G_grown^2, G_clean.
constexpr std::size_t kTable1Columns = 7;
/// The six steps of Table 2: segmentation, G_all, G_pruned_mst, G_pruned_branches,
/// G_grown (removal of wrong endings + grow and connect), G_clean.
constexpr std::size_t kTable2Columns = 6;

/// One row pair of Table 1 and one row of Table 2.
struct PaperRow {
  std::string name;          ///< "phone", "pump", "rocker arm"
  std::size_t points = 0;    ///< the size of the point cloud
  std::array<std::size_t, kTable1Columns> edges{};
  std::array<std::size_t, kTable1Columns> vertices{};
  /// Seconds on the paper's Pentium 4, 3.20 GHz; G_grown is the sum of its two times, the
  /// wrong endings' and grow and connect's, kept apart in wrong_endings_seconds.
  std::array<double, kTable2Columns> seconds{};
  double wrong_endings_seconds = 0;
};

/// The paper's three rows: phone, pump, rocker arm.
const std::vector<PaperRow>& paper_rows();
/// The paper's row of that name; throws std::out_of_range if there is none.
const PaperRow& paper_row(const std::string& name);

/// The same columns measured in a run of ours (Report of extract_feature_lines).
PaperRow table_row(const std::string& name, const Report& report);

/// The names of the columns, for tables ("G_all", ..., "G_clean"; "Segment", ...).
const std::array<const char*, kTable1Columns>& table1_column_names();
const std::array<const char*, kTable2Columns>& table2_column_names();

/// How far ours may be from the paper on the rocker arm, the one model both have: every
/// count of Table 1 and every ratio between consecutive columns within this fraction of
/// the paper's (bench/results/paper_tables.md states it; tests/test_paper.cpp checks it).
constexpr double kPaperTolerance = 0.15;

/// The relative difference (ours - paper) / paper.
inline double relative_difference(double ours, double paper) { return (ours - paper) / paper; }

}  // namespace featurelines::tools
