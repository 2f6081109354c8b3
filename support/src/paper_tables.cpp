// The seed paper's Tables 1 and 2, copied from its section 4. See the header.
#include "featurelines/tools/paper_tables.h"

#include <stdexcept>

namespace featurelines::tools {

const std::vector<PaperRow>& paper_rows() {
  // Table 2 lists G_grown as "0.05 + 0.21": removal of wrong endings + grow and connect.
  static const std::vector<PaperRow> rows = {
      {"phone", 8636, {2584, 1213, 799, 419, 378, 394, 378}, {844, 844, 816, 816, 816, 400, 381},
       {3.32, 0.48, 0.06, 0.01, 0.05 + 0.21, 0.02}, 0.05},
      {"pump", 7587, {5002, 2959, 1364, 847, 732, 859, 818},
       {1666, 1666, 1477, 1477, 1477, 878, 831}, {2.95, 0.53, 0.11, 0.01, 0.02 + 2.67, 0.06}, 0.02},
      {"rocker arm", 30132, {6702, 3409, 1960, 956, 849, 941, 911},
       {2253, 2253, 2098, 2098, 2098, 957, 927}, {26.95, 1.55, 0.19, 0.02, 0.06 + 2.3, 0.05},
       0.06},
  };
  return rows;
}

const PaperRow& paper_row(const std::string& name) {
  for (const PaperRow& row : paper_rows())
    if (row.name == name) return row;
  throw std::out_of_range("no row '" + name + "' in the paper's tables");
}

PaperRow table_row(const std::string& name, const Report& r) {
  PaperRow row;
  row.name = name;
  row.points = r.point_count;
  const GraphSize graphs[kTable1Columns] = {r.g_all,          r.g_large_neighbors,
                                            r.g_pruned_mst,   r.g_pruned_branches,
                                            r.g_grown_wrong_endings, r.g_grown, r.g_clean};
  for (std::size_t i = 0; i < kTable1Columns; ++i) {
    row.edges[i] = graphs[i].edges;
    row.vertices[i] = graphs[i].vertices;
  }
  row.seconds = {r.seconds_segmentation, r.seconds_g_all, r.seconds_pruned_mst,
                 r.seconds_pruned_branches, r.seconds_wrong_endings + r.seconds_grow_connect,
                 r.seconds_clean};
  row.wrong_endings_seconds = r.seconds_wrong_endings;
  return row;
}

const std::array<const char*, kTable1Columns>& table1_column_names() {
  static const std::array<const char*, kTable1Columns> names = {
      "G_all", "G_large_nb", "G_pruned_mst", "G_pruned_branches", "G_grown^1", "G_grown^2",
      "G_clean"};
  return names;
}

const std::array<const char*, kTable2Columns>& table2_column_names() {
  static const std::array<const char*, kTable2Columns> names = {
      "Segment", "G_all", "G_pruned_mst", "G_pruned_branches", "G_grown", "G_clean"};
  return names;
}

}  // namespace featurelines::tools
