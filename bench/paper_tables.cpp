// The seed paper's Tables 1 and 2 next to ours (issue 14): the rocker arm of the shared data
// sampled at the paper's 30,132 points, and our phone and pump housing shapes at the
// paper's phone and pump sizes, run with the --paper preset (paper_parameters()). Writes
// bench/results/paper_tables.md; run it through bench/run_paper_tables.sh.
#include "featurelines/parameters.h"
#include "featurelines/pipeline.h"
#include "featurelines/tools/paper_tables.h"
#include "featurelines/tools/sampling.h"
#include "featurelines/tools/shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fl = featurelines;
namespace tools = featurelines::tools;

constexpr std::uint64_t kSeed = 2005;
constexpr int kRepeats = 3;  // the times are the fastest of this many identical runs

struct Run {
  tools::PaperRow row;
  fl::Report report;
};

Run run(const std::string& name, const std::vector<fl::Vec3>& cloud, const fl::Parameters& p) {
  Run best;
  for (int i = 0; i < kRepeats; ++i) {
    const fl::Result result = fl::extract_feature_lines(cloud, p);
    const tools::PaperRow row = tools::table_row(name, result.report);
    if (i == 0) {
      best = {row, result.report};
      continue;
    }
    for (std::size_t c = 0; c < tools::kTable2Columns; ++c)
      best.row.seconds[c] = std::min(best.row.seconds[c], row.seconds[c]);
    best.row.wrong_endings_seconds =
        std::min(best.row.wrong_endings_seconds, row.wrong_endings_seconds);
  }
  return best;
}

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string percent(double fraction) {
  char b[64];
  std::snprintf(b, sizeof b, "%+.0f%%", 100.0 * fraction);
  return b;
}

// "-3%", in bold with a mark when beyond the tolerance.
std::string flagged(double fraction, bool check) {
  const std::string text = percent(fraction);
  return check && std::abs(fraction) > tools::kPaperTolerance ? "**" + text + " (>15%)**" : text;
}

struct Check {
  int count = 0, beyond = 0;
};

std::string table1(const tools::PaperRow& paper, const std::vector<Run>& runs,
                   const std::vector<std::string>& labels, bool check, Check& checked) {
  const auto& names = tools::table1_column_names();
  std::ostringstream out;
  out << "| " << paper.name << " |";
  for (const char* n : names) out << " " << n << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < names.size(); ++i) out << "---:|";
  out << "\n";
  const auto counts = [&](const char* what, const tools::PaperRow& row, bool edges) {
    out << "| " << what << " |";
    for (std::size_t i = 0; i < tools::kTable1Columns; ++i)
      out << " " << (edges ? row.edges[i] : row.vertices[i]) << " |";
    out << "\n";
  };
  const auto differences = [&](const tools::PaperRow& row, bool edges, bool is_checked) {
    out << "| vs paper |";
    for (std::size_t i = 0; i < tools::kTable1Columns; ++i) {
      const double d = tools::relative_difference(double(edges ? row.edges[i] : row.vertices[i]),
                                                  double(edges ? paper.edges[i] : paper.vertices[i]));
      if (is_checked) {
        ++checked.count;
        checked.beyond += std::abs(d) > tools::kPaperTolerance;
      }
      out << " " << flagged(d, is_checked) << " |";
    }
    out << "\n";
  };
  const auto ratios = [&](const char* what, const tools::PaperRow& row, bool edges,
                          bool is_checked) {
    out << "| " << what << " | |";
    for (std::size_t i = 1; i < tools::kTable1Columns; ++i) {
      const double a = double(edges ? row.edges[i] : row.vertices[i]);
      const double b = double(edges ? row.edges[i - 1] : row.vertices[i - 1]);
      const double pa = double(edges ? paper.edges[i] : paper.vertices[i]);
      const double pb = double(edges ? paper.edges[i - 1] : paper.vertices[i - 1]);
      std::string cell = fixed(a / b, 3);
      if (&row != &paper) {
        const double d = tools::relative_difference(a / b, pa / pb);
        if (is_checked) {
          ++checked.count;
          checked.beyond += std::abs(d) > tools::kPaperTolerance;
        }
        cell += " (" + flagged(d, is_checked) + ")";
      }
      out << " " << cell << " |";
    }
    out << "\n";
  };
  for (bool edges : {true, false}) {
    const char* kind = edges ? "edges" : "vertices";
    counts((std::string("**paper**, ") + kind).c_str(), paper, edges);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      counts((labels[r] + ", " + kind).c_str(), runs[r].row, edges);
      differences(runs[r].row, edges, check && r == 0);
    }
    ratios((std::string("paper, ratio to the column before")).c_str(), paper, edges, false);
    for (std::size_t r = 0; r < runs.size(); ++r)
      ratios((labels[r] + ", ratio (vs paper)").c_str(), runs[r].row, edges, check && r == 0);
  }
  return out.str();
}

std::string table2(const tools::PaperRow& paper, const Run& ours) {
  const auto& names = tools::table2_column_names();
  std::ostringstream out;
  out << "| " << paper.name << " |";
  for (const char* n : names) out << " " << n << " |";
  out << " total |\n|---|";
  for (std::size_t i = 0; i <= names.size(); ++i) out << "---:|";
  out << "\n";
  double paper_total = 0, our_total = 0;
  out << "| paper, Pentium 4 3.2 GHz (s) |";
  for (std::size_t i = 0; i < tools::kTable2Columns; ++i) {
    paper_total += paper.seconds[i];
    out << " " << (i == 4 ? fixed(paper.wrong_endings_seconds, 2) + " + " +
                                fixed(paper.seconds[i] - paper.wrong_endings_seconds, 2)
                          : fixed(paper.seconds[i], 2))
        << " |";
  }
  out << " " << fixed(paper_total, 2) << " |\n| --paper, 1 thread (s) |";
  for (std::size_t i = 0; i < tools::kTable2Columns; ++i) {
    our_total += ours.row.seconds[i];
    out << " " << (i == 4 ? fixed(ours.row.wrong_endings_seconds, 4) + " + " +
                                fixed(ours.row.seconds[i] - ours.row.wrong_endings_seconds, 4)
                          : fixed(ours.row.seconds[i], 4))
        << " |";
  }
  out << " " << fixed(our_total, 3) << " |\n| paper / ours |";
  for (std::size_t i = 0; i < tools::kTable2Columns; ++i)
    out << " " << (ours.row.seconds[i] > 0 ? fixed(paper.seconds[i] / ours.row.seconds[i], 0)
                                           : std::string("-"))
        << "x |";
  out << " " << fixed(paper_total / our_total, 0) << "x |\n";
  return out.str();
}

int main_checked(int argc, char** argv) {
  std::string data = FEATURELINES_DATA_DIR, out_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--data" && i + 1 < argc) data = argv[++i];
    else if (arg == "--out" && i + 1 < argc) out_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: featurelines_paper_tables [--data DIR] [--out FILE.md]\n");
      return 2;
    }
  }
  fl::Parameters paper = fl::paper_parameters();
  paper.threads = 1;  // the paper's times are of one processor
  // The switches: our defaults with the paper's steps only.
  fl::Parameters switches;
  switches.segmentation.peel_crease_boundaries = false;
  switches.polish.enabled = false;
  switches.segmentation.normals = fl::NormalEstimation::one_ring_pca;
  switches.graph.max_new_edge_factor = 0;
  switches.threads = 1;

  const tools::PaperRow& rocker_paper = tools::paper_row("rocker arm");
  const tools::TriangleMesh rocker_mesh = tools::read_triangle_mesh(data + "/rocker_arm_ajacobson.obj");
  const auto rocker = tools::sample_surface(rocker_mesh, rocker_paper.points, kSeed);
  const tools::Shape phone = tools::make_phone(), pump = tools::make_pump_housing();
  const auto phone_cloud = tools::sample_surface(phone.mesh, tools::paper_row("phone").points, kSeed);
  const auto pump_cloud = tools::sample_surface(pump.mesh, tools::paper_row("pump").points, kSeed);

  const Run rocker_run = run("rocker arm", rocker, paper);
  const Run rocker_switches = run("rocker arm", rocker, switches);
  const Run phone_run = run("phone", phone_cloud, paper);
  const Run pump_run = run("pump", pump_cloud, paper);

  std::ostringstream md;
  md << "# The paper's Tables 1 and 2, reproduced with `--paper`\n\n"
        "Made by `bash bench/run_paper_tables.sh` (bench/paper_tables.cpp): each cloud sampled "
        "uniformly by area with seed 2005 at the paper's size, run with the `--paper` preset "
        "(`featurelines::paper_parameters()`, README \"The paper's method\") on 1 thread; "
        "the times are the fastest of "
     << kRepeats
     << " identical runs. The paper's numbers are from its section 4 (Tables 1 and 2).\n\n"
        "- **rocker arm**: `../shared/data/rocker_arm_ajacobson.obj` (the paper's model), "
     << rocker.size()
     << " points.\n"
        "- **phone**: not the paper's cloud (a scan of a phone detail) but our own shape "
        "resembling it, `make_phone()` (a 0.5 x 1.0 x 0.12 slab with filleted vertical edges "
        "and 13 raised keys), "
     << phone_cloud.size()
     << " points.\n"
        "- **pump**: our `make_pump_housing()` (a block with two through bores), "
     << pump_cloud.size()
     << " points.\n\n"
        "**Tolerance** (checked by `tests/test_paper.cpp` on the same rocker-arm sampling): on "
        "the rocker arm, every count of Table 1 and every ratio between consecutive columns "
        "of the `--paper` row within "
     << int(tools::kPaperTolerance * 100)
     << "% of the paper's. The phone and the pump are other shapes than the paper's: their "
        "counts differ for that reason; their ratios show whether each step removes as much "
        "as the paper's does.\n\n";

  md << "## Table 1: graph sizes\n\n"
        "Rows \"vs paper\": (ours - paper) / paper. Ratio rows: each column divided by the one "
        "before it (G_large_nb / G_all, G_pruned_mst / G_large_nb, ...), ours with its "
        "difference from the paper's ratio.\n\n";
  Check checked;
  md << table1(rocker_paper, {rocker_run, rocker_switches},
               {"`--paper`", "the issue's switches"}, true, checked)
     << "\n`--paper` on the rocker arm: " << checked.count << " counts and ratios checked, "
     << checked.beyond << " beyond " << int(tools::kPaperTolerance * 100) << "%. "
     << "The issue's switches are `--no-peel --no-polish --normals one_ring "
        "--max-new-edge-factor 0` on our defaults (not checked): they keep our large-neighbour "
        "search (every large segment within 2 steps) and our outlier test, scan-line "
        "neighbourhoods and capped threshold.\n\n";
  Check unchecked;
  md << table1(tools::paper_row("phone"), {phone_run}, {"`--paper` (our phone)"}, false,
               unchecked)
     << "\n"
     << table1(tools::paper_row("pump"), {pump_run}, {"`--paper` (our pump housing)"}, false,
               unchecked)
     << "\n";
  const auto large_per_small = [](const Run& r) {
    return double(r.report.g_large_neighbors.edges) / double(r.report.small_segment_count);
  };
  char line[400];
  std::snprintf(line, sizeof line,
                "Large neighbours per small segment (G_large_nb edges / G_pruned_mst "
                "vertices): paper rocker arm %.2f, phone %.2f, pump %.2f; ours %.2f, %.2f, %.2f "
                "(the issue's switches on the rocker arm: %.2f).\n\n",
                3409.0 / 2098, 1213.0 / 816, 2959.0 / 1477, large_per_small(rocker_run),
                large_per_small(phone_run), large_per_small(pump_run),
                large_per_small(rocker_switches));
  md << line;
  md << "## Table 2: time per step\n\n"
        "Ours on this machine (shared with other work while it ran) against the paper's "
        "Pentium 4 at 3.20 GHz (2005, an implementation the authors \"did not optimize ... "
        "for execution speed\"). G_grown is removal of wrong endings + grow and connect, as in "
        "the paper.\n\n"
     << table2(rocker_paper, rocker_run) << "\n"
     << table2(tools::paper_row("phone"), phone_run) << "\n"
     << table2(tools::paper_row("pump"), pump_run) << "\n";
  std::ifstream notes(std::string(FEATURELINES_SOURCE_DIR) + "/bench/paper_tables_notes.md");
  if (notes) md << notes.rdbuf();

  if (out_path.empty()) {
    std::fputs(md.str().c_str(), stdout);
  } else {
    std::ofstream file(out_path);
    file << md.str();
    if (!file) throw std::runtime_error("cannot write " + out_path);
    std::printf("wrote %s (rocker arm: %d of %d beyond the tolerance)\n", out_path.c_str(),
                checked.beyond, checked.count);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return main_checked(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "featurelines_paper_tables: error: %s\n", e.what());
    return 1;
  }
}
