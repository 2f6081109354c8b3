// featurelines: closed sharp feature lines of a point cloud, from the command line.
// The program only parses flags, reads, calls the library and writes: no algorithm here.
#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/pipeline.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

namespace {

using featurelines::Parameters;

/// A default of the usage text, e.g. "8" or "0.5": shortest round form.
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string number(long long value) { return std::to_string(value); }

/// The usage text, with the defaults of a default-constructed Parameters (never hard-coded,
/// so the text follows the library).
std::string usage() {
  const Parameters d;
  const auto& seg = d.segmentation;
  const auto& graph = d.graph;
  return std::string(
             "usage: featurelines INPUT [-o LINES.obj] [options]\n"
             "\n"
             "Finds the closed sharp feature lines of a point cloud (Demarsin et al. 2005).\n"
             "INPUT: .ply, .off, .obj (the vertices are the points) or .xyz/.txt\n"
             "       (\"x y z\" or \"x y z nx ny nz\" per line, '#' comments).\n"
             "\n"
             "output:\n"
             "  -o, --output FILE          the feature lines as OBJ (v and l lines)\n"
             "  --report                   print the paper's Table 1 (graph sizes) and Table 2 (times)\n"
             "  --segments-ply FILE        the points coloured by segment (binary PLY): smooth\n"
             "                             (large) segments in random colours, small ones black\n"
             "step 1, segmentation:\n"
             "  --k N                      neighbours for the 1-ring triangulation (default ") +
         number(static_cast<long long>(seg.k)) +
         ")\n"
         "  --alpha DEG                max normal angle between neighbours of a segment (" +
         number(seg.alpha_degrees) +
         ")\n"
         "  --beta DEG                 max angle to the segment's seed normal (" +
         number(seg.beta_degrees) +
         ")\n"
         "  --normals auto|one_ring|knn|input\n"
         "                             normal estimation: auto picks one_ring on clean\n"
         "                             clouds and knn on noisy ones" +
         (seg.normals == featurelines::NormalEstimation::automatic ? " (default)" : "") +
         ";\n"
         "                             PCA of the 1-ring (the paper" +
         (seg.normals == featurelines::NormalEstimation::one_ring_pca ? ", default" : "") +
         "),\n"
         "                             PCA of the k nearest" +
         (seg.normals == featurelines::NormalEstimation::knn_pca ? " (default)" : "") +
         ", or the normals in INPUT" +
         (seg.normals == featurelines::NormalEstimation::input ? " (default)" : "") +
         "\n"
         "  --noise-threshold X        auto: noise level above which knn normals are used (" +
         number(seg.noise_threshold) +
         ")\n"
         "  --high-noise-threshold X   auto: noise level above which the 2k nearest give the\n"
         "                             normals (" +
         number(seg.high_noise_threshold) +
         ")\n"
         "  --seed N                   seed of the region-growing seed choice (" +
         std::to_string(seg.seed) +
         ")\n"
         "steps 2-6, graphs:\n"
         "  --large-segment-size N     segments smaller than N points are feature candidates;\n"
         "                             0 = the mean segment size (default " +
         number(static_cast<long long>(graph.large_segment_size)) +
         ")\n"
         "  --large-neighbor-depth N   search depth for large neighbours of a small segment (" +
         number(static_cast<long long>(graph.large_neighbor_search_depth)) +
         ")\n"
         "  --long-branch N            LONG_BRANCH of the branch pruning, in edges (" +
         number(static_cast<long long>(graph.long_branch)) +
         ")\n"
         "  --min-component N          remove components of fewer vertices (" +
         number(static_cast<long long>(graph.min_component_size)) +
         ")\n"
         "  --mst-weights reciprocal|euclidean\n"
         "                             MST weights between small segments: 1/distance (the\n"
         "                             paper" +
         (graph.mst_weights == featurelines::MstWeights::reciprocal_distance ? ", default" : "") +
         ") or distance" +
         (graph.mst_weights == featurelines::MstWeights::euclidean_distance ? " (default)" : "") +
         "\n"
         "  --max-new-edge-factor X    refuse grown/connected edges longer than X times the\n"
         "                             median edge; 0 = no limit, the paper (default " +
         number(graph.max_new_edge_factor) +
         ")\n"
         "  --no-peel                  step 1b (ours) off: keep the boundaries between large\n"
         "                             segments that meet at a shallow crease" +
         (seg.peel_crease_boundaries ? "" : " (default)") +
         "\n"
         "step 7, polishing (ours, not in the paper):\n"
         "  --no-polish                skip step 7 and output the paper's G_clean: no moving\n"
         "                             of vertices onto the crease, no merging, no gap closing" +
         (graph.polish ? "" : " (default)") +
         "\n"
         "  --gap-closing-factor X     join line ends closer than X times the median edge by\n"
         "                             direction; 0 = no gap closing (default " +
         number(graph.gap_closing_factor) +
         ")\n"
         "  --min-crease-angle DEG     drop line vertices where the surfaces on both sides\n"
         "                             meet at less than DEG degrees; 0 = keep all (" +
         number(graph.min_crease_angle_degrees) +
         ")\n"
         "scans (ours, issue 12):\n"
         "  --keep-outliers            keep the points off the surface (default: set aside)\n"
         "  --drop-border-lines        drop line vertices on the border of the scanned region\n"
         "  --borders FILE.obj         also write the border of the scanned region as lines\n"
         "other:\n"
         "  --threads N                worker threads, 0 = all cores (default " +
         number(static_cast<long long>(d.threads)) +
         "); the result\n"
         "                             does not depend on it\n"
         "  -h, --help                 this text\n"
         "\n"
         "Exit status: 0 on success, 1 on an error (message on stderr), 2 on bad flags.\n";
}

struct UsageError {
  std::string message;
};

struct Options {
  std::string input;
  std::string output;
  std::string segments_ply;
  std::string borders;  ///< --borders: the border of the scanned region as OBJ lines
  bool report = false;
  bool help = false;
  Parameters parameters;
};

long long parse_integer(const std::string& flag, const std::string& text, long long lo,
                        long long hi) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  if (r.ec != std::errc() || r.ptr != end || value < lo || value > hi)
    throw UsageError{flag + " expects an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + text + "'"};
  return value;
}

std::uint64_t parse_seed(const std::string& flag, const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  if (r.ec != std::errc() || r.ptr != end)
    throw UsageError{flag + " expects a non-negative integer, got '" + text + "'"};
  return value;
}

double parse_real(const std::string& flag, const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(value))
    throw UsageError{flag + " expects a number, got '" + text + "'"};
  return value;
}

Options parse(int argc, char** argv) {
  Options o;
  auto& seg = o.parameters.segmentation;
  auto& graph = o.parameters.graph;
  constexpr long long int_max = std::numeric_limits<int>::max();
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      o.help = true;
      return o;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      if (!o.input.empty()) throw UsageError{"more than one input file ('" + arg + "')"};
      o.input = arg;
      continue;
    }
    // "--flag=value" or "--flag value".
    std::string value;
    bool has_inline_value = false;
    if (const auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_inline_value = true;
    }
    if (arg == "--report") {
      if (has_inline_value) throw UsageError{"--report takes no value"};
      o.report = true;
      continue;
    }
    if (arg == "--no-peel") {
      if (has_inline_value) throw UsageError{"--no-peel takes no value"};
      seg.peel_crease_boundaries = false;
      continue;
    }
    if (arg == "--keep-outliers") {
      if (has_inline_value) throw UsageError{"--keep-outliers takes no value"};
      seg.remove_outliers = false;
      continue;
    }
    if (arg == "--drop-border-lines") {
      if (has_inline_value) throw UsageError{"--drop-border-lines takes no value"};
      graph.drop_border_lines = true;
      continue;
    }
    if (arg == "--no-polish") {
      if (has_inline_value) throw UsageError{"--no-polish takes no value"};
      graph.polish = false;
      continue;
    }
    static const char* const value_flags[] = {
        "-o", "--output", "--segments-ply", "--borders", "--k", "--alpha", "--beta", "--normals", "--noise-threshold", "--high-noise-threshold", "--seed",
        "--large-segment-size", "--large-neighbor-depth", "--long-branch", "--min-component",
        "--mst-weights", "--max-new-edge-factor", "--gap-closing-factor", "--min-crease-angle",
        "--threads"};
    if (std::find(std::begin(value_flags), std::end(value_flags), arg) == std::end(value_flags))
      throw UsageError{"unknown option '" + arg + "'"};
    if (!has_inline_value) {
      if (i + 1 >= argc) throw UsageError{arg + " needs a value"};
      value = argv[++i];
    }
    if (arg == "-o" || arg == "--output") {
      o.output = value;
    } else if (arg == "--segments-ply") {
      o.segments_ply = value;
    } else if (arg == "--borders") {
      o.borders = value;
      o.parameters.border_lines = true;
    } else if (arg == "--k") {
      seg.k = static_cast<int>(parse_integer(arg, value, 0, int_max));
    } else if (arg == "--alpha") {
      seg.alpha_degrees = parse_real(arg, value);
    } else if (arg == "--beta") {
      seg.beta_degrees = parse_real(arg, value);
    } else if (arg == "--normals") {
      if (value == "auto") {
        seg.normals = featurelines::NormalEstimation::automatic;
      } else if (value == "one_ring") {
        seg.normals = featurelines::NormalEstimation::one_ring_pca;
      } else if (value == "knn") {
        seg.normals = featurelines::NormalEstimation::knn_pca;
      } else if (value == "input") {
        seg.normals = featurelines::NormalEstimation::input;
      } else {
        throw UsageError{"--normals expects auto, one_ring, knn or input, got '" + value + "'"};
      }
    } else if (arg == "--high-noise-threshold") {
      seg.high_noise_threshold = parse_real(arg, value);
    } else if (arg == "--noise-threshold") {
      seg.noise_threshold = parse_real(arg, value);
    } else if (arg == "--seed") {
      seg.seed = parse_seed(arg, value);
    } else if (arg == "--large-segment-size") {
      graph.large_segment_size = static_cast<int>(parse_integer(arg, value, 0, int_max));
    } else if (arg == "--large-neighbor-depth") {
      graph.large_neighbor_search_depth = static_cast<int>(parse_integer(arg, value, 0, int_max));
    } else if (arg == "--long-branch") {
      graph.long_branch = static_cast<int>(parse_integer(arg, value, 1, int_max));
    } else if (arg == "--min-component") {
      graph.min_component_size = static_cast<int>(parse_integer(arg, value, 0, int_max));
    } else if (arg == "--mst-weights") {
      if (value == "reciprocal") {
        graph.mst_weights = featurelines::MstWeights::reciprocal_distance;
      } else if (value == "euclidean") {
        graph.mst_weights = featurelines::MstWeights::euclidean_distance;
      } else {
        throw UsageError{"--mst-weights expects reciprocal or euclidean, got '" + value + "'"};
      }
    } else if (arg == "--max-new-edge-factor") {
      graph.max_new_edge_factor = parse_real(arg, value);
    } else if (arg == "--gap-closing-factor") {
      graph.gap_closing_factor = parse_real(arg, value);
    } else if (arg == "--min-crease-angle") {
      graph.min_crease_angle_degrees = parse_real(arg, value);
    } else if (arg == "--threads") {
      o.parameters.threads = static_cast<int>(parse_integer(arg, value, 0, 1024));
    }
  }
  if (o.input.empty()) throw UsageError{"no input file"};
  if (o.output.empty() && !o.report && o.segments_ply.empty() && o.borders.empty())
    throw UsageError{"nothing to do: give -o FILE, --report or --segments-ply FILE"};
  return o;
}

/// A colour per segment id, stable across runs: splitmix64 of the id, kept light so the
/// black feature candidates stand out.
featurelines::Rgb segment_color(featurelines::Index segment) {
  std::uint64_t z = (static_cast<std::uint64_t>(segment) + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return {static_cast<std::uint8_t>(80 + (z & 0xff) % 176),
          static_cast<std::uint8_t>(80 + ((z >> 8) & 0xff) % 176),
          static_cast<std::uint8_t>(80 + ((z >> 16) & 0xff) % 176)};
}

int run(const Options& o) {
  const featurelines::PointCloud cloud = featurelines::read_point_cloud(o.input);
  if (o.parameters.segmentation.normals == featurelines::NormalEstimation::input &&
      cloud.normals.empty())
    throw featurelines::InvalidInput("'" + o.input +
                                     "' has no normals, which --normals input needs.");

  featurelines::Progress progress;
  const bool show_progress = ::isatty(STDERR_FILENO) != 0;
  if (show_progress)
    progress = [](double fraction, const char* step) {
      std::fprintf(stderr, "\r[%3d%%] %-40s", static_cast<int>(std::lround(100 * fraction)), step);
      std::fflush(stderr);
      return true;
    };
  const featurelines::Result result = featurelines::extract_feature_lines(
      cloud.points, o.parameters, progress, cloud.normals.empty() ? nullptr : &cloud.normals);
  if (show_progress) std::fprintf(stderr, "\r%-47s\r", "");

  if (!o.output.empty()) featurelines::write_lines_obj(o.output, result.lines);
  if (!o.borders.empty()) featurelines::write_lines_obj(o.borders, result.border_lines);
  if (!o.segments_ply.empty()) {
    std::vector<featurelines::Rgb> colors(cloud.points.size());
    for (std::size_t i = 0; i < colors.size(); ++i) {
      const auto s = result.segment_of_point[i];
      colors[i] = s < result.segment_is_large.size() && result.segment_is_large[s]
                      ? segment_color(s)
                      : featurelines::Rgb{0, 0, 0};
    }
    featurelines::write_colored_point_cloud_ply(o.segments_ply, cloud.points, colors);
  }

  std::printf("%zu points, %zu segments (%zu small): %zu line vertices, %zu line edges%s%s\n",
              result.report.point_count, result.report.segment_count,
              result.report.small_segment_count, result.lines.n_vertices(),
              result.lines.n_edges(), o.output.empty() ? "" : " -> ", o.output.c_str());
  if (o.report)
    std::printf("\n%s\n%s", featurelines::format_table1(result.report).c_str(),
                featurelines::format_table2(result.report).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "featurelines: %s\n\n%s", e.message.c_str(), usage().c_str());
    return 2;
  }
  if (options.help) {
    std::fputs(usage().c_str(), stdout);
    return 0;
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "featurelines: error: %s\n", e.what());
    return 1;
  }
}
