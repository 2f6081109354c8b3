// The report printed as the paper's Table 1 (graph sizes) and Table 2 (times).
#include "featurelines/pipeline.h"

#include <cstdio>
#include <string>

namespace featurelines {
namespace {

std::string row(const char* label, const std::size_t (&values)[8]) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%-9s %8zu %12zu %10zu %12zu %10zu %10zu %10zu %8zu\n", label,
                values[0], values[1], values[2], values[3], values[4], values[5], values[6],
                values[7]);
  return buffer;
}

}  // namespace

std::string format_table1(const Report& r) {
  const GraphSize g[8] = {r.g_all,     r.g_large_neighbors,     r.g_pruned_mst,
                          r.g_pruned_branches, r.g_grown_wrong_endings, r.g_grown,
                          r.g_clean,     r.g_polished};
  std::size_t edges[8], vertices[8];
  for (int i = 0; i < 8; ++i) {
    edges[i] = g[i].edges;
    vertices[i] = g[i].vertices;
  }
  char header[512];
  std::snprintf(header, sizeof header,
                "Table 1: graph sizes (%zu points, %zu segments, %zu small; large >= %zu "
                "points)\n%-9s %8s %12s %10s %12s %10s %10s %10s %8s\n",
                r.point_count, r.segment_count, r.small_segment_count, r.large_segment_size, "",
                "G_all", "G_large_nb", "G_pr_mst", "G_pr_branch", "G_grown^1", "G_grown^2",
                "G_clean", "G_final*");
  char normals[160];
  std::snprintf(normals, sizeof normals, "normals: %s%s", r.normals,
                r.noise_level > 0 ? "" : "\n");
  std::string noise;
  if (r.noise_level > 0) {
    char buffer[80];
    std::snprintf(buffer, sizeof buffer, " (measured noise level %.3f)\n", r.noise_level);
    noise = buffer;
  }
  char outliers[120] = "";
  if (r.outlier_count > 0)
    std::snprintf(outliers, sizeof outliers, "outliers set aside: %zu points off the surface\n",
                  r.outlier_count);
  return header + row("Edges", edges) + row("Vertices", vertices) + normals + noise + outliers +
         "* ours, not in the paper: step 7, vertices on the crease, parallel chains merged, gaps "
         "closed, corners joined\n";
}

std::string format_table2(const Report& r) {
  char buffer[512];
  const double total = r.seconds_segmentation + r.seconds_g_all + r.seconds_pruned_mst +
                       r.seconds_pruned_branches + r.seconds_wrong_endings +
                       r.seconds_grow_connect + r.seconds_clean + r.seconds_polish;
  std::snprintf(buffer, sizeof buffer,
                "Table 2: time per step (s)\n%-8s %8s %8s %8s %11s %17s %9s %8s %8s\n"
                "%-8s %8.3f %8.3f %8.3f %11.3f %8.3f + %6.3f %9.3f %8.3f %8.3f\n",
                "", "Segment", "G_all", "G_pr_mst", "G_pr_branch", "G_grown", "G_clean",
                "G_final*", "total", "Time", r.seconds_segmentation, r.seconds_g_all,
                r.seconds_pruned_mst, r.seconds_pruned_branches, r.seconds_wrong_endings,
                r.seconds_grow_connect, r.seconds_clean, r.seconds_polish, total);
  return buffer;
}

}  // namespace featurelines
