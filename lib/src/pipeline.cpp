// Algorithm 1 composed: the data flows forward through the six steps, each timed and
// measured for the report (the paper's Tables 1 and 2).
#include "featurelines/pipeline.h"

#include "featurelines/clean_up.h"
#include "featurelines/crease_test.h"
#include "featurelines/data_borders.h"
#include "featurelines/empty_space.h"
#include "featurelines/errors.h"
#include "featurelines/feature_graph.h"
#include "featurelines/grow_connect.h"
#include "featurelines/prune_branches.h"
#include "featurelines/pruned_mst.h"
#include "featurelines/segment_graph.h"
#include "featurelines/peel_boundaries.h"
#include "featurelines/polish.h"
#include "featurelines/segmentation.h"

#include "internal/large_buffers.h"
#include "segmentation/cloud_checks.h"

#include <OpenMesh/Core/Utils/PropertyManager.hh>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace featurelines {
namespace {

GraphSize size_of(const FeatureGraph& g) { return {g.vertex_count(), g.edge_count()}; }

// Sets the OpenMP thread count for the run and restores the caller's on exit.
class ThreadScope {
 public:
  explicit ThreadScope(int threads) : previous_(omp_get_max_threads()) {
    if (threads > 0) omp_set_num_threads(threads);
  }
  ~ThreadScope() { omp_set_num_threads(previous_); }
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

 private:
  int previous_;
};

// Times each step and reports progress; the callback may cancel between steps.
class StepClock {
 public:
  explicit StepClock(const Progress& progress) : progress_(progress) {}
  /// Announces the step about to run and returns the seconds since the last call.
  double next(double fraction, const char* step) {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    if (progress_ && !progress_(fraction, step)) throw Cancelled();
    return seconds;
  }

 private:
  const Progress& progress_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

LineMesh to_line_mesh(const FeatureGraph& g_clean, std::size_t segment_count,
                      const std::vector<float>& crease_angles, Result& result) {
  LineMesh lines;
  auto segment = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, int>(lines,
                                                                          kLineSegmentProperty);
  auto angle =
      OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, float>(lines, kLineCreaseAngleProperty);
  std::vector<LineMesh::VertexHandle> handle(g_clean.slot_count());
  for (Index v : g_clean.vertices()) {
    handle[v] = lines.add_vertex(g_clean.position(v));
    segment[handle[v]] = v < segment_count ? static_cast<int>(v) : -1;
    angle[handle[v]] = crease_angles[v];
    result.line_vertex_segment.push_back(v < segment_count ? v : kNoSegment);
    result.line_vertex_crease_angle.push_back(crease_angles[v]);
  }
  for (const Edge& e : g_clean.edges()) lines.new_edge(handle[e.first], handle[e.second]);
  return lines;
}

Result run_algorithm_1(const std::vector<Vec3>& points, const Parameters& parameters,
                       const Progress& progress, const std::vector<Vec3>* input_normals) {
  const ThreadScope threads(parameters.threads);
  const GraphParameters& gp = parameters.graph;
  const PolishParameters& pp = parameters.polish;
  const CleanUpParameters cleaning{gp.min_component_size, gp.long_branch};

  Result result;
  Report& report = result.report;
  report.point_count = points.size();
  StepClock clock(progress);

  clock.next(0.0, "first-order segmentation");
  // Step 1 takes most of the time: its parts report as 0 .. 70 %.
  Progress step1_progress;
  if (progress)
    step1_progress = [&progress](double fraction, const char* part) {
      return progress(0.70 * fraction, part);
    };
  FirstOrderSegmentation step1 =
      segment_point_cloud(points, parameters.segmentation, input_normals, step1_progress);
  report.seconds_segmentation = clock.next(0.70, "G_all");
  report.noise_level = step1.noise_level;
  report.spread_ratio = step1.spread_ratio;
  switch (step1.normals_used) {
    case NormalEstimation::one_ring_pca: report.normals = "1-ring PCA"; break;
    case NormalEstimation::knn_pca:
      report.normals = step1.normals_neighbors > step1.k_used ? "2k-nearest PCA"
                                                                           : "k-nearest PCA";
      break;
    default: report.normals = "input normals"; break;
  }

  // The small/large threshold is that of the segmentation itself: peeling adds many
  // one-point segments, which must not lower the mean size the paper's heuristic takes.
  // (With exact normals the mean is a face's size: automatic_large_segment_size caps it.)
  // The outliers' one-point segments are no segments of the surface: not in the mean.
  report.outlier_count = step1.outlier_count;
  const int large_segment_size =
      gp.large_segment_size != 0 ? gp.large_segment_size
      : gp.plain_mean_segment_size
          ? int(mean_segment_size(step1.segmentation))
          : int(automatic_large_segment_size(step1.segmentation, step1.outlier_count));
  if (parameters.segmentation.peel_crease_boundaries) {
    BoundaryPeelingParameters peeling;
    peeling.large_segment_size = Index(large_segment_size);
    peeling.min_crease_angle_degrees = parameters.min_crease_angle_degrees;
    peel_crease_boundaries(step1.one_rings, step1.normals, peeling, step1.segmentation);
  }
  const SegmentGraph g_all = build_segment_graph(points, step1.one_rings, step1.segmentation,
                                                 large_segment_size);
  const IndexLists large_neighbors = find_large_neighbors(g_all, gp.large_neighbor_search_depth, gp.nearest_large_neighbors);
  report.seconds_g_all = clock.next(0.85, "G_pruned_mst");
  report.segment_count = g_all.vertex_count();
  report.large_segment_size = g_all.large_segment_size;
  for (char large : g_all.is_large) report.small_segment_count += large ? 0 : 1;
  report.g_all = {g_all.vertex_count(), g_all.edge_count()};
  report.g_large_neighbors = {g_all.vertex_count(), large_neighbors.items.size()};

  FeatureGraph graph = pruned_minimum_spanning_tree(g_all, gp.mst_weights);
  report.seconds_pruned_mst = clock.next(0.90, "G_pruned_branches");
  report.g_pruned_mst = size_of(graph);

  graph = prune_short_branches(std::move(graph), gp.long_branch);
  report.seconds_pruned_branches = clock.next(0.92, "removal of wrong endings");
  report.g_pruned_branches = size_of(graph);

  graph = remove_wrong_endings(std::move(graph), gp.long_branch);
  if (pp.enabled && pp.repeat_short_ending_removal) {
    // Step 7, item 0 (polish.h): passes for the one-edge tails a pass leaves (rule 2 as in
    // every pass) until none removes an edge.
    for (std::size_t before = graph.edge_count() + 1; graph.edge_count() != before;) {
      before = graph.edge_count();
      graph = remove_wrong_endings(std::move(graph), pp.short_ending_long_branch);
    }
  }
  report.seconds_wrong_endings = clock.next(0.93, "grow and connect");
  report.g_grown_wrong_endings = size_of(graph);

  graph = grow_and_connect(std::move(graph), g_all, large_neighbors, gp.max_new_edge_factor);
  // Ours (issue 12): no edge across empty space, from here on (empty_space.h).
  const std::vector<double>& spacing_of_point = step1.point_spacing;
  const std::vector<double> spacing_of_segment =
      segment_spacing(spacing_of_point, step1.segmentation);
  LongEdgeParameters long_edges;
  long_edges.factor = pp.enabled ? pp.max_edge_spacings : 0.0;
  cut_edges_across_empty_space(graph, points, spacing_of_point, spacing_of_segment, long_edges);
  report.seconds_grow_connect = clock.next(0.97, "G_clean");
  report.g_grown = size_of(graph);

  graph = clean_up(std::move(graph), cleaning);
  report.seconds_clean = clock.next(0.98, "polishing");
  report.g_clean = size_of(graph);

  // Step 7, ours (polish.h): the paper's G_clean ends at the representative points of the
  // segments, where step 7 starts from.
  CreaseTestParameters crease_test;
  // Automatic: the scale follows the normals' own smoothing (their neighbourhood), so
  // that the fits see the noise averaged out (measured on the curved set, issue 11). With
  // k-nearest normals the smaller scale 3 keeps more true creases, and the cap at the inner
  // angle keeps its noise off smooth surfaces (bench/README.md, issue 11, fifth round).
  // Wide: averaged over more than k neighbours (the 2k nearest of the noisiest clouds, or
  // the 2k lists of scan lines).
  const bool knn_normals = step1.normals_used == NormalEstimation::knn_pca;
  const bool wide_normals = knn_normals && step1.normals_neighbors > parameters.segmentation.k;
  const bool k_nearest_normals = knn_normals && !wide_normals;
  crease_test.scale_spacings =
      pp.crease_test_scale != 0 ? pp.crease_test_scale
      : step1.normals_used == NormalEstimation::one_ring_pca ? 2.0
      : wide_normals                                         ? 5.0
      : k_nearest_normals                                     ? 3.0
                                                             : 4.0;
  crease_test.cap_at_inner_angle = pp.crease_test_scale == 0 && k_nearest_normals;
  // Ours (issue 12): the border of the scanned region, dropped from the lines or output.
  DataBorder border;
  if ((pp.enabled && pp.drop_border_lines) || parameters.border_lines) {
    border = find_data_border(step1.one_rings, step1.on_hull);
    report.border_point_count = border.point_count;
  }
  std::vector<float> crease_angles;  // per slot, degrees (crease_test.h)
  if (pp.enabled) {
    const PolishContext context{points,
                                step1,
                                g_all,
                                spacing_of_point,
                                spacing_of_segment,
                                parameters.min_crease_angle_degrees,
                                crease_test,
                                cleaning,
                                &border,
                                !wide_normals};
    PolishReport polished;
    graph = polish(std::move(graph), context, pp, polished);
    crease_angles = std::move(polished.crease_angles);
    report.border_vertex_count = polished.border_vertex_count;
  } else {
    crease_angles = measure_crease_angles(graph, points, step1, g_all.is_large, crease_test);
  }
  if (parameters.border_lines) result.border_lines = border_line_mesh(points, border);
  fill_unmeasured_crease_angles(graph, crease_angles);
  report.seconds_polish = clock.next(1.0, "done");
  report.g_polished = size_of(graph);

  result.lines = to_line_mesh(graph, g_all.vertex_count(), crease_angles, result);
  result.normals = std::move(step1.normals);
  result.segment_of_point = std::move(step1.segmentation.segment_of_point);
  result.segment_is_large = g_all.is_large;
  return result;
}

/// Where the steps see the cloud: point p at (p - offset) * 2^exponent. Both are exact in
/// float: the power of two because it changes the exponents only, the offset because it is
/// used only on an axis where it exceeds the size of the cloud 64 times, so that every
/// coordinate there is within a factor 2 of it (Sterbenz: the difference is exact).
struct Placement {
  int exponent = 0;
  float offset[3] = {0, 0, 0};
  bool identity() const {
    return exponent == 0 && offset[0] == 0 && offset[1] == 0 && offset[2] == 0;
  }
  Vec3 to_steps(const Vec3& p) const {
    return Vec3(std::ldexp(p[0] - offset[0], exponent), std::ldexp(p[1] - offset[1], exponent),
                std::ldexp(p[2] - offset[2], exponent));
  }
  Vec3 from_steps(const Vec3& q) const {
    return Vec3(std::ldexp(q[0], -exponent) + offset[0], std::ldexp(q[1], -exponent) + offset[1],
                std::ldexp(q[2], -exponent) + offset[2]);
  }
};

/// The identity for a cloud of a size in [2^-20, 2^20] near the origin (and when there is
/// nothing to place: no points, all equal, a non-finite coordinate; step 1 rejects those).
/// Else the power of two that brings the size of the bounding box into [1, 2), and the
/// offset of the axes far from the origin.
Placement placement_of(const std::vector<Vec3>& points) {
  Placement placement;
  if (points.empty()) return placement;
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) lo[d] = hi[d] = points[0][d];
  for (const Vec3& p : points)
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(p[d])) return placement;
      lo[d] = std::min(lo[d], double(p[d]));
      hi[d] = std::max(hi[d], double(p[d]));
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(extent > 0)) return placement;
  if (extent < 0x1.0p-20 || extent > 0x1.0p20) placement.exponent = -std::ilogb(extent);
  for (int d = 0; d < 3; ++d) {
    const float centre = float((lo[d] + hi[d]) / 2);
    if (std::abs(centre) >= 64 * extent) placement.offset[d] = centre;
  }
  return placement;
}

}  // namespace

// The steps work on float positions and their squared distances, which overflow beyond
// 1e19 and lose their precision below 1e-19; a few use absolute floors near 1e-300; and
// means of positions far from the origin keep fewer bits. So a cloud far from unit size or
// far from the origin runs placed there exactly (see Placement): the same shape to the last
// bit, hence the same decisions, all relative to the cloud; the lines are placed back.
// Clouds of ordinary sizes and places run as they are.
Result extract_feature_lines(const std::vector<Vec3>& points, const Parameters& parameters,
                             const Progress& progress, const std::vector<Vec3>* input_normals) {
  validate(parameters);
  const Placement placement = placement_of(points);
  if (placement.identity()) return run_algorithm_1(points, parameters, progress, input_normals);
  // The input as given is checked first: the float resolution of its coordinates decides
  // whether it is collinear, and a subnormal cloud scaled up would hide it.
  detail::check_segmentation_input(points, parameters.segmentation);
  std::vector<Vec3> placed = detail::large_vector<Vec3>(points.size(), Vec3(0, 0, 0));
  for (std::size_t i = 0; i < points.size(); ++i) placed[i] = placement.to_steps(points[i]);
  Result result = run_algorithm_1(placed, parameters, progress, input_normals);
  for (auto v : result.lines.vertices())
    result.lines.set_point(v, placement.from_steps(result.lines.point(v)));
  return result;
}

Result extract_feature_lines(const PointCloudMesh& cloud, const Parameters& parameters,
                             const Progress& progress) {
  std::vector<Vec3> points;
  detail::reserve_large(points, cloud.n_vertices());
  std::vector<Vec3> normals;
  const bool use_normals = parameters.segmentation.normals == NormalEstimation::input;
  if (use_normals && !cloud.has_vertex_normals())
    throw InvalidInput("normals=input was asked for, but the point cloud has no normals");
  for (auto v : cloud.vertices()) {
    points.push_back(cloud.point(v));
    if (use_normals) normals.push_back(cloud.normal(v));
  }
  return extract_feature_lines(points, parameters, progress, use_normals ? &normals : nullptr);
}

void store_point_results(PointCloudMesh& cloud, const Result& result) {
  if (result.segment_of_point.size() != cloud.n_vertices())
    throw InvalidInput("the result belongs to a cloud of another size");
  if (!cloud.has_vertex_normals()) cloud.request_vertex_normals();
  auto segment = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, int>(cloud, "v:segment");
  for (auto v : cloud.vertices()) {
    cloud.set_normal(v, result.normals[v.idx()]);
    segment[v] = static_cast<int>(result.segment_of_point[v.idx()]);
  }
}

}  // namespace featurelines
