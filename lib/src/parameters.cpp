// The parameter table (parameter_table.h) and the checks made from it.
#include "featurelines/parameter_table.h"

#include "featurelines/errors.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace featurelines {
namespace {

// Accessors of one field: a whole-number field (int, std::uint64_t, bool, an enum) or a
// real one. Values pass as double (parameter_table.h); whole ones go through long long so
// that an enum or a bool converts explicitly.
#define FEATURELINES_WHOLE_FIELD(path)                                                     \
  [](const Parameters& p) { return double(static_cast<long long>(p.path)); },              \
      [](Parameters& p, double v) {                                                        \
        p.path = static_cast<decltype(p.path)>(static_cast<long long>(v));                 \
      }
#define FEATURELINES_REAL_FIELD(path) \
  [](const Parameters& p) { return double(p.path); }, [](Parameters& p, double v) { p.path = v; }

constexpr double kIntMax = 2147483647.0;  // the largest int
constexpr double kSeedMax = 9007199254740992.0;  // 2^53: every seed a double holds exactly

constexpr ParameterKind kInteger = ParameterKind::integer;
constexpr ParameterKind kReal = ParameterKind::real;
constexpr ParameterKind kBoolean = ParameterKind::boolean;
constexpr ParameterKind kChoice = ParameterKind::choice;
constexpr ParameterGroup kBasic = ParameterGroup::basic;
constexpr ParameterGroup kAdvanced = ParameterGroup::advanced;

const char* const kStep1 = "step 1, segmentation";
const char* const kGraphs = "steps 2-6, graphs";
const char* const kStep7 = "step 7, polishing (ours, not in the paper)";
const char* const kOther = "other";

// HOW TO ADD A PARAMETER: add its field (with its default and a comment saying why) to the
// options struct of its stage (segmentation.h, graph_parameters.h, polish.h, or Parameters
// itself when stages share it), then one entry below. The program's flag and --help, the
// MeshLab dialogs, the benchmarks' keys and validate() follow at once. Two generated texts
// must then be refreshed, and tests say so when they are stale: README's parameter table
// (test_parameters prints the table README should hold) and the shipped MeshLab scripts
// (build/plugin/featurelines_mlx basic > samples/feature_lines.mlx, and `all` >
// samples/feature_lines_all_parameters.mlx; ctest -R meshlab_plugin.script). Put it in
// the basic group only if a user of the MeshLab dialog should see it first: that dialog
// must still fit a 1366x768 screen (scripts/meshlab_dialog_screenshot.sh shows it).
//
// Fields: key, flag, MeshLab name, MeshLab label, --help placeholder, --help section,
// help, MeshLab tooltip, kind, min, max, min exclusive, group, choices, accessors.
// Upper bounds are where a larger value stops making sense or starts to cost time out of
// proportion (LONG_BRANCH 180 took 15 s on 2,000 points), not measured optima.
std::vector<ParameterDescriptor> make_table() {
  return {
      {"segmentation.k", "k", "K", "Neighbours (k)", "N", kStep1,
       "nearest neighbours from which the 1-ring is triangulated",
       "Number of nearest neighbours from which each point's 1-ring (its ring of Delaunay "
       "neighbours) is built. Raising it makes the 1-rings more robust to uneven sampling but "
       "is slower.",
       kInteger, 4, 1000, false, kBasic, {}, FEATURELINES_WHOLE_FIELD(segmentation.k)},
      {"segmentation.alpha_degrees", "alpha", "AlphaDegrees", "Max angle to neighbour (deg)",
       "DEG", kStep1, "max angle between the normals of adjacent points of a segment",
       "Alpha: a point joins a segment only if its normal differs from its neighbour's in the "
       "segment by less than this angle. Raising it gives bigger segments that may swallow "
       "gentle creases; lowering it splits curved surfaces into more segments.",
       kReal, 0, 90, true, kBasic, {}, FEATURELINES_REAL_FIELD(segmentation.alpha_degrees)},
      {"segmentation.beta_degrees", "beta", "BetaDegrees", "Max angle to seed (deg)", "DEG",
       kStep1, "max angle between a point's normal and its segment's seed normal",
       "Beta: a point joins a segment only if its normal differs from the segment's seed "
       "normal by less than this angle, so a segment cannot grow over a sharp edge. Raising "
       "it lets segments grow over shallower edges, which then are not found.",
       kReal, 0, 90, true, kBasic, {}, FEATURELINES_REAL_FIELD(segmentation.beta_degrees)},
      {"segmentation.normals", "normals", "NormalEstimation", "Normal estimation", nullptr,
       kStep1,
       "normal estimation: one_ring = PCA of the 1-ring (the paper), knn = PCA of the k "
       "nearest, input = the normals of the input, auto = one_ring on clean clouds and knn "
       "on noisy ones",
       "How each point's normal is estimated. 1-ring PCA (the paper) is sharpest at the edges "
       "but sensitive to noise; k nearest neighbours PCA is smoother and more robust to "
       "noise; the layer's own normals uses the normals the layer already has; automatic "
       "measures the noise and picks 1-ring PCA or k nearest neighbours PCA.",
       kChoice, 0, 3, false, kAdvanced,
       {{"one_ring", "1-ring PCA (paper)"},
        {"knn", "k nearest neighbours PCA"},
        {"input", "Layer's own normals"},
        {"auto", "Automatic (1-ring if clean, k nearest if noisy)"}},
       FEATURELINES_WHOLE_FIELD(segmentation.normals)},
      {"segmentation.noise_threshold", "noise-threshold", "NoiseThreshold", "Noise threshold",
       "X", kStep1,
       "auto normals: noise level (lower quartile of the plane-fit residual / neighbour "
       "distance) above which a cloud is noisy and the k nearest give the normals",
       "For automatic normals: the noise level (the lower quartile of the plane-fit residual "
       "per neighbour distance) "
       "above which k nearest neighbours PCA is used. Raising it keeps the sharper 1-ring "
       "normals on noisier clouds.",
       kReal, 0, 10, false, kAdvanced, {},
       FEATURELINES_REAL_FIELD(segmentation.noise_threshold)},
      {"segmentation.high_noise_threshold", "high-noise-threshold", "HighNoiseThreshold",
       "High noise threshold", "X", kStep1,
       "auto normals: noise level above which the 2k nearest give the normals",
       "For automatic normals: above this noise level the normals are fitted to twice as "
       "many neighbours. Raising it keeps the sharper, smaller neighbourhoods on very noisy "
       "clouds.",
       kReal, 0, 10, false, kAdvanced, {},
       FEATURELINES_REAL_FIELD(segmentation.high_noise_threshold)},
      {"segmentation.seed", "seed", "Seed", "Random seed", "N", kStep1,
       "seed of the random choice of region-growing seeds",
       "Seed of the random choice of region-growing seeds. The same seed gives the same "
       "result; another seed gives a slightly different segmentation.",
       kInteger, 0, kSeedMax, false, kAdvanced, {}, FEATURELINES_WHOLE_FIELD(segmentation.seed)},
      {"segmentation.peel_crease_boundaries", "peel", "PeelCreaseBoundaries",
       "Find shallow creases (not in the paper)", nullptr, kStep1,
       "step 1b (ours): peel the boundaries between large segments that meet at a shallow "
       "crease into feature candidates",
       "An extra step, not in the paper: where two smooth patches meet at a shallow crease "
       "with no feature points between them, their boundary points become feature "
       "candidates. Off gives the paper's segmentation, which misses such creases.",
       kBoolean, 0, 1, false, kAdvanced, {},
       FEATURELINES_WHOLE_FIELD(segmentation.peel_crease_boundaries)},
      {"segmentation.remove_outliers", "remove-outliers", "RemoveOutliers",
       "Set outliers aside (not in the paper)", nullptr, kStep1,
       "ours: points off the surface (judged from their neighbourhoods) take no part in "
       "the segmentation and never become line vertices",
       "Points that lie off the surface, such as stray scanner points, are set aside before "
       "the segmentation, so that no line runs out to them. Off keeps every point.",
       kBoolean, 0, 1, false, kAdvanced, {},
       FEATURELINES_WHOLE_FIELD(segmentation.remove_outliers)},
      {"segmentation.outlier_ratio", "outlier-ratio", "OutlierRatio", "Outlier ratio", "X",
       kStep1,
       "outliers: a point whose mean neighbour distance exceeds this factor times the lower "
       "quartile of its neighbours' is off the surface",
       "How far a point's neighbours may be, compared with its neighbours' own, before it "
       "counts as an outlier. Lowering it sets more points aside.",
       kReal, 1, 100, false, kAdvanced, {}, FEATURELINES_REAL_FIELD(segmentation.outlier_ratio)},
      {"segmentation.adapt_to_scan_lines", "adapt-to-scan-lines", "AdaptToScanLines",
       "Adapt to scan lines (not in the paper)", nullptr, kStep1,
       "ours: when the nearest neighbours line up along scan lines, neighbourhoods of 2k "
       "neighbours",
       "On scans whose points lie along parallel lines the k nearest neighbours all lie on "
       "one line; the neighbourhoods are then taken twice as large.",
       kBoolean, 0, 1, false, kAdvanced, {},
       FEATURELINES_WHOLE_FIELD(segmentation.adapt_to_scan_lines)},
      {"segmentation.min_spread_ratio", "min-spread-ratio", "MinSpreadRatio",
       "Scan line spread ratio", "X", kStep1,
       "scan lines: below this median spread ratio of the neighbourhoods (about 0.75 on an "
       "even sample) the cloud counts as made of scan lines",
       "The median ratio of the second to the largest spread of the neighbourhoods below "
       "which the points count as lined up along scan lines.",
       kReal, 0, 1, false, kAdvanced, {},
       FEATURELINES_REAL_FIELD(segmentation.min_spread_ratio)},
      {"graph.large_segment_size", "large-segment-size", "LargeSegmentSize",
       "Large segment size (0 = auto)", "N", kGraphs,
       "segments with fewer points are feature candidates; 0 = the paper's mean segment size, "
       "at most half the size of the segment holding the median point",
       "Segments with fewer points than this are small, i.e. feature candidates. 0 uses the "
       "paper's heuristic, the mean segment size. Raising it turns more segments into "
       "candidates: more and thicker lines.",
       kInteger, 0, kIntMax, false, kBasic, {},
       FEATURELINES_WHOLE_FIELD(graph.large_segment_size)},
      {"graph.plain_mean_segment_size", "plain-mean-size", "PlainMeanSegmentSize",
       "Plain mean segment size (paper)", nullptr, kGraphs,
       "with large-segment-size 0: the threshold is the plain mean segment size (the paper), "
       "not capped at half the median point's segment size",
       "With an automatic large segment size: on, the threshold is the mean size of all "
       "segments, as in the paper; off caps it at half the size of the segment holding the "
       "median point, so that clouds with exact normals (one segment per face) still have "
       "small segments.",
       kBoolean, 0, 1, false, kAdvanced, {},
       FEATURELINES_WHOLE_FIELD(graph.plain_mean_segment_size)},
      {"graph.large_neighbor_search_depth", "large-neighbor-depth", "LargeNeighborSearchDepth",
       "Large neighbour search depth", "N", kGraphs,
       "steps through small segments when looking for a small segment's large neighbours",
       "How many steps through neighbouring small segments the search for a small segment's "
       "large neighbours may take. Raising it finds large neighbours across wider bands of "
       "small segments, so more gaps can be closed, at some risk of wrong connections.",
       kInteger, 0, 20, false, kAdvanced, {},
       FEATURELINES_WHOLE_FIELD(graph.large_neighbor_search_depth)},
      {"graph.nearest_large_neighbors", "nearest-large-neighbors", "NearestLargeNeighbors",
       "Nearest large neighbours only (paper)", nullptr, kGraphs,
       "the search for a small segment's large neighbours stops at the first step that finds "
       "one (the paper's figure 14); off: all within the depth",
       "On, a small segment's large neighbours are the large segments nearest to it: those "
       "it touches, or if none, those the nearest small segments touch (the paper's figure "
       "14). Off collects every large segment within the search depth, which lets grow and "
       "connect close more gaps but also make more wrong connections.",
       kBoolean, 0, 1, false, kAdvanced, {},
       FEATURELINES_WHOLE_FIELD(graph.nearest_large_neighbors)},
      {"graph.long_branch", "long-branch", "LongBranch", "Long branch (edges)", "N", kGraphs,
       "LONG_BRANCH of Algorithms 2 and 3: shorter branches (in edges) are pruned",
       "LONG_BRANCH of the paper: branches shorter than this many edges count as short and "
       "are pruned at junctions or removed as wrong endings. Raising it prunes more side "
       "branches and can remove short real lines.",
       kInteger, 1, 50, false, kAdvanced, {}, FEATURELINES_WHOLE_FIELD(graph.long_branch)},
      {"graph.min_component_size", "min-component", "MinComponentSize",
       "Min line component (vertices)", "N", kGraphs,
       "step 6: line components with fewer vertices are removed",
       "Connected pieces of lines with fewer vertices than this are removed as noise in the "
       "final clean-up. Raising it removes longer isolated pieces.",
       kInteger, 0, kIntMax, false, kBasic, {},
       FEATURELINES_WHOLE_FIELD(graph.min_component_size)},
      {"graph.mst_weights", "mst-weights", "MstWeights", "MST weights", nullptr, kGraphs,
       "weights between small segments in the spanning tree: reciprocal = 1/distance (the "
       "paper), euclidean = the distance (section 3's counter-example)",
       "Weight of a graph edge between two small segments in the minimum spanning tree. 1 / "
       "distance (the paper) keeps the gaps in the lines small so they can be closed; "
       "distance is the paper's counter-example, for comparison.",
       kChoice, 0, 1, false, kAdvanced,
       {{"reciprocal", "1 / distance (paper)"}, {"euclidean", "distance"}},
       FEATURELINES_WHOLE_FIELD(graph.mst_weights)},
      {"graph.max_new_edge_factor", "max-new-edge-factor", "MaxNewEdgeFactor",
       "Max new edge (x median, 0 = off)", "X", kGraphs,
       "grow and connect refuses edges longer than this times the median edge; 0 = no limit "
       "(the paper)",
       "When growing and connecting line ends, refuse a new edge longer than this many times "
       "the median edge length of the lines (relative, so it works at any scale). 0 is the "
       "paper's rule, no limit. Lowering it stops long wrong shortcuts across the surface but "
       "may leave gaps open; raising it closes wider gaps.",
       kReal, 0, 1000, false, kAdvanced, {},
       FEATURELINES_REAL_FIELD(graph.max_new_edge_factor)},
      {"polish.enabled", "polish", "Polish", "Polish lines (not in the paper)", nullptr, kStep7,
       "step 7 (ours): lines moved onto the crease, doubled lines merged, gaps closed, "
       "corners joined; off gives the paper's G_clean",
       "An extra final step, not in the paper: moves the line vertices onto the crease, "
       "merges the doubled lines this makes, removes thin loops and closes the remaining gaps "
       "by direction. Off gives the paper's result as is: lines that zigzag along the band "
       "of feature points, with more gaps.",
       kBoolean, 0, 1, false, kBasic, {}, FEATURELINES_WHOLE_FIELD(polish.enabled)},
      {"polish.gap_closing_factor", "gap-closing-factor", "GapClosingFactor",
       "Gap closing (x median, 0 = off)", "X", kStep7,
       "step 7: line ends closer than this times the median edge are joined by direction; "
       "0 = no gap closing",
       "In the polishing step, line ends closer than this many times the median edge length "
       "of the lines (relative, so it works at any scale) are joined when the lines point at "
       "each other. Raising it closes wider gaps, at some risk of wrong joins; 0 closes no "
       "gaps. Used only when polishing is on.",
       kReal, 0, 1000, false, kAdvanced, {}, FEATURELINES_REAL_FIELD(polish.gap_closing_factor)},
      {"min_crease_angle_degrees", "min-crease-angle", "MinCreaseAngleDegrees",
       "Min crease angle (deg)", "DEG", kStep7,
       "creases shallower than this (between the normals of the two sides) are not feature "
       "lines: step 1b does not peel them, step 7 drops their vertices; 0 = keep all",
       "Where the surfaces on the two sides meet at less than this angle (between their "
       "normals), there is no feature line: the shallow-crease step does not look there and "
       "polishing drops the line vertices. Raising it keeps only sharper edges; 0 keeps "
       "all.",
       kReal, 0, 90, false, kBasic, {}, FEATURELINES_REAL_FIELD(min_crease_angle_degrees)},
      {"polish.two_scale_crease_test", "crease-test", "TwoScaleCreaseTest",
       "Creases, not bends (not in the paper)", nullptr, kStep7,
       "step 7 (ours): keep a line vertex only where the normal jumps (the two sides fitted "
       "within r and 2r keep their angle), not where the surface bends smoothly",
       "Tells creases from smooth bends (fillets, cylinders, freeform patches): the two "
       "sides of each line vertex are fitted at two scales; across a crease the angle stays, "
       "across a bend it grows with the scale. Off keeps lines along fillets and on curved "
       "surfaces.",
       kBoolean, 0, 1, false, kAdvanced, {},
       FEATURELINES_WHOLE_FIELD(polish.two_scale_crease_test)},
      {"polish.crease_test_scale", "crease-test-scale", "CreaseTestScale",
       "Crease test scale (spacings, 0 = auto)", "X", kStep7,
       "step 7: the inner scale r of the crease test in local sample spacings (2r is the "
       "outer); 0 = automatic (2 on clean clouds, 3 or 5 on noisy ones), else at least 1",
       "The inner radius of the crease test's fits, in sample spacings. Larger fits see "
       "through more noise but merge creases that lie close together and take short fillets "
       "for creases; 0 chooses it from the noise level.",
       kReal, 0, 20, false, kAdvanced, {}, FEATURELINES_REAL_FIELD(polish.crease_test_scale)},
      {"polish.max_edge_spacings", "max-edge-spacings", "MaxEdgeSpacings",
       "Max edge (local spacings, 0 = off)", "X", kStep7,
       "steps 6-7: a line edge longer than this many local sample spacings is removed where "
       "it crosses empty space and split where it runs over the surface; 0 = keep all",
       "A line edge longer than this many local sample spacings is checked against the "
       "points: across empty space (a hole, a gap between scans) it is removed, over the "
       "surface it is split. Lowering it checks shorter edges.",
       kReal, 0, 1000, false, kAdvanced, {}, FEATURELINES_REAL_FIELD(polish.max_edge_spacings)},
      {"polish.drop_border_lines", "drop-border-lines", "DropBorderLines",
       "Drop lines on the data border", nullptr, kStep7,
       "step 7: line vertices on the border of the scanned region are dropped (off: it also "
       "drops creases where scan stripes end)",
       "Removes line vertices on the border of the scanned region (the edge of the view, "
       "hole rims, occlusion silhouettes), which are no creases.",
       kBoolean, 0, 1, false, kAdvanced, {}, FEATURELINES_WHOLE_FIELD(polish.drop_border_lines)},
      {"threads", "threads", "Threads", "Threads (0 = all cores)", "N", kOther,
       "worker threads, 0 = all cores; the result does not depend on it",
       "Worker threads for the per-point steps; 0 uses all cores. The result does not "
       "depend on it, only the time does.",
       kInteger, 0, 1024, false, kAdvanced, {}, FEATURELINES_WHOLE_FIELD(threads)},
  };
}

#undef FEATURELINES_WHOLE_FIELD
#undef FEATURELINES_REAL_FIELD

std::string number_text(double value) {
  char text[40];
  if (std::abs(value) < 1e16 && value == std::floor(value))
    std::snprintf(text, sizeof text, "%.0f", value);
  else
    std::snprintf(text, sizeof text, "%g", value);
  return text;
}

bool is_whole_kind(ParameterKind kind) { return kind != ParameterKind::real; }

std::string normalized(std::string name) {
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

}  // namespace

const std::vector<ParameterDescriptor>& parameter_table() {
  static const std::vector<ParameterDescriptor> table = make_table();
  return table;
}

const ParameterDescriptor* find_parameter(const std::string& name) {
  const std::string wanted = normalized(name);
  for (const ParameterDescriptor& d : parameter_table()) {
    const std::string key = d.key;
    const std::string field = key.substr(key.rfind('.') + 1);  // npos + 1 == 0
    if (wanted == normalized(d.flag) || wanted == normalized(field)) return &d;
  }
  return nullptr;
}

std::string format_parameter_range(const ParameterDescriptor& d) {
  switch (d.kind) {
    case ParameterKind::boolean: return "true or false";
    case ParameterKind::choice: {
      std::string names;
      for (const ParameterChoice& c : d.choices) names += (names.empty() ? "" : ", ") + std::string(c.name);
      return names;
    }
    default:
      return (d.min_exclusive ? "(" : "[") + number_text(d.min) + ", " + number_text(d.max) + "]";
  }
}

std::string format_parameter_value(const ParameterDescriptor& d, double value) {
  switch (d.kind) {
    case ParameterKind::boolean: return value != 0 ? "true" : "false";
    case ParameterKind::choice: {
      const auto i = static_cast<long long>(value);
      return i >= 0 && std::size_t(i) < d.choices.size() ? d.choices[std::size_t(i)].name
                                                         : number_text(value);
    }
    default: return number_text(value);
  }
}

void check_parameter_value(const ParameterDescriptor& d, double value, const std::string& name) {
  const bool in_range = std::isfinite(value) && (d.min_exclusive ? value > d.min : value >= d.min) &&
                        value <= d.max && (!is_whole_kind(d.kind) || value == std::floor(value));
  if (in_range) return;
  std::string range = format_parameter_range(d);
  if (d.kind == ParameterKind::integer) range = "an integer in " + range;
  else if (d.kind == ParameterKind::real) range = "in " + range;
  else if (d.kind == ParameterKind::choice) range = "one of " + range;
  throw InvalidInput(name + " must be " + range + ", got " + number_text(value));
}

double parse_parameter_value(const ParameterDescriptor& d, const std::string& text,
                             const std::string& name) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto malformed = [&](const std::string& expected) {
    return InvalidInput(name + " expects " + expected + ", got '" + text + "'");
  };
  switch (d.kind) {
    case ParameterKind::integer: {
      long long value = 0;  // 64 bits: a huge value is out of range, not wrapped around
      const auto r = std::from_chars(begin, end, value);
      if (r.ec == std::errc::result_out_of_range && r.ptr == end)
        throw InvalidInput(name + " must be an integer in " + format_parameter_range(d) +
                           ", got " + text);
      if (r.ec != std::errc() || r.ptr != end || text.empty())
        throw malformed("an integer in " + format_parameter_range(d));
      check_parameter_value(d, double(value), name);
      return double(value);
    }
    case ParameterKind::real: {
      double value = 0;
      const auto r = std::from_chars(begin, end, value);
      if (r.ec != std::errc() || r.ptr != end || text.empty() || !std::isfinite(value))
        throw malformed("a number in " + format_parameter_range(d));
      check_parameter_value(d, value, name);
      return value;
    }
    case ParameterKind::boolean:
      if (text == "1" || text == "true" || text == "on" || text == "yes") return 1;
      if (text == "0" || text == "false" || text == "off" || text == "no") return 0;
      throw malformed("true or false (on/off, yes/no, 1/0)");
    case ParameterKind::choice:
      for (std::size_t i = 0; i < d.choices.size(); ++i)
        if (text == d.choices[i].name) return double(i);
      throw malformed("one of " + format_parameter_range(d));
  }
  throw malformed("a value");
}

void validate(const Parameters& parameters) {
  for (const ParameterDescriptor& d : parameter_table())
    check_parameter_value(d, d.get(parameters), "parameter " + std::string(d.key) + " (--" + d.flag + ")");
  // The library-only fields of step 7 (polish.h), not in the table.
  const PolishParameters& p = parameters.polish;
  if (p.short_ending_long_branch < 1)
    throw InvalidInput("parameter polish.short_ending_long_branch must be >= 1");
  if (!(p.merge_radius_factor >= 0 && p.merge_radius_factor <= 1000))
    throw InvalidInput("parameter polish.merge_radius_factor must be in [0, 1000]");
  if (!(p.doubled_tail_factor >= 0 && p.doubled_tail_factor <= 1000))
    throw InvalidInput("parameter polish.doubled_tail_factor must be in [0, 1000]");
  if (!(p.junction_shift_factor >= 0 && p.junction_shift_factor <= 1000))
    throw InvalidInput("parameter polish.junction_shift_factor must be in [0, 1000]");
  if (!(p.junction_line_tolerance >= 0 && p.junction_line_tolerance <= 1000))
    throw InvalidInput("parameter polish.junction_line_tolerance must be in [0, 1000]");
  if (!(p.end_join_factor >= 0 && p.end_join_factor <= 1000))
    throw InvalidInput("parameter polish.end_join_factor must be in [0, 1000]");
  if (p.max_short_cycle_edges < 0 || p.max_short_cycle_edges > 1000)
    throw InvalidInput("parameter polish.max_short_cycle_edges must be in [0, 1000]");
  if (!(p.max_spike_angle_degrees >= 0 && p.max_spike_angle_degrees <= 180))
    throw InvalidInput("parameter polish.max_spike_angle_degrees must be in [0, 180]");
  if (p.crease_test_scale != 0 && p.crease_test_scale < 1)
    throw InvalidInput("parameter polish.crease_test_scale (--crease-test-scale) must be 0 "
                       "(automatic) or in [1, 20] sample spacings");
}

Parameters paper_parameters() {
  Parameters p;
  SegmentationParameters& s = p.segmentation;
  // 2.2: "The normal vectors are estimated by the PCA analysis of the 1-ring neighbors".
  s.normals = NormalEstimation::one_ring_pca;
  // Ours, not in the paper: step 1b, the outlier test, the scan-line neighbourhoods.
  s.peel_crease_boundaries = false;
  s.remove_outliers = false;
  s.adapt_to_scan_lines = false;
  // 2.2: "we choose a random seed from the points which do not belong to a segment yet";
  // the reference normal of beta is the seed's normal (grow_regions), the breadth-first
  // order is the paper's ("first all neighbors of a point are treated").
  // k, alpha and beta: the paper gives no values ("the threshold angles of the
  // segmentation step" must be set, 5): ours stay.

  GraphParameters& g = p.graph;
  // 2.4: "taking the average of all sizes of segments is a good heuristic to separate the
  // small segments from the larger ones": the plain mean, not our capped one.
  g.large_segment_size = 0;
  g.plain_mean_segment_size = true;
  // 2.6.4: G_large_neighbors "connects each small segment with large neighboring segments,
  // found by recursively searching the neighboring segments"; figure 14: s, which touches
  // only small segments, finds n1 and n2 through them, and i2, "completely surrounded by
  // one large segment", finds "only one large neighbor". Read: a small segment's large
  // neighbours are the large segments nearest to it in steps through small segments (its
  // adjacent ones if it has any); the recursion has no depth of its own (the table's
  // largest). Table 1 (rocker arm): 3409 edges for 2098 small segments, 1.6 each; this
  // reading gives 1.4, all large segments within 2 steps 2.7.
  g.nearest_large_neighbors = true;
  g.large_neighbor_search_depth = 20;
  // 2.5: "Setting the value of this parameter [LONG_BRANCH] to 5 gave good results".
  g.long_branch = 5;
  // 2.4: "weights of edges between small segments are calculated as the inverse of the
  // distance between the representation points", 3: reciprocal, not Euclidean.
  g.mst_weights = MstWeights::reciprocal_distance;
  // 2.6: no length limit on grown or connected edges (the paper accepts "three long
  // edges" in figure 5).
  g.max_new_edge_factor = 0;
  // 2.6.1, 2.6.2 and 2.6.4 as grow_connect.cpp implements them (no option): grow to an
  // isolated vertex with "two common large neighboring segments" (case 1) before one
  // that has one common and a pair of neighbouring others (case 2), among equals "the
  // vertex which maximizes the angle in s between the two incident edges"; grow every
  // endpoint one step, then connect ("we alternate growing and connecting"), the same
  // two cases for connecting.
  // 2.7: "small components ... can be removed": the paper gives no size; ours (5) stays.

  // Step 7 is ours: off gives the paper's G_clean as the result.
  p.polish.enabled = false;
  return p;
}

std::string parameter_markdown_table() {
  const Parameters defaults;
  std::string out = "| parameter | flag | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const ParameterDescriptor& d : parameter_table()) {
    const std::string flag = d.kind == ParameterKind::boolean
                                 ? "`--" + std::string(d.flag) + "`, `--no-" + d.flag + "`"
                                 : "`--" + std::string(d.flag) + "`";
    out += "| `" + std::string(d.key) + "` | " + flag + " | " +
           format_parameter_value(d, d.get(defaults)) + " | " + format_parameter_range(d) +
           " | " + d.help + " |\n";
  }
  return out;
}

}  // namespace featurelines
