// MeshLab 2020.09 filter plugin around featurelines::extract_feature_lines. See the header.
//
// What this file does, and nothing more: declare the parameters (the library's, with its
// defaults), copy them into featurelines::Parameters, convert the layer's vertices, map the
// progress callback, turn exceptions into a failed filter, and publish the result as a new
// edge layer plus per-point colours. The algorithm is entirely in the library.

#include "filter_featurelines.h"

#include <featurelines/errors.h>
#include <featurelines/parameters.h>
#include <featurelines/pipeline.h>

#include <vcg/complex/algorithms/update/bounding.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <new>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

const char* const kFilterName = "Extract Feature Lines from Point Cloud";
const char* const kLayerName = "Feature lines";

// Parameter names: the <Param name="..."> of a .mlx script (samples/feature_lines.mlx).
const char* const kK = "K";
const char* const kAlpha = "AlphaDegrees";
const char* const kBeta = "BetaDegrees";
const char* const kNormals = "NormalEstimation";
const char* const kNoiseThreshold = "NoiseThreshold";
const char* const kHighNoiseThreshold = "HighNoiseThreshold";
const char* const kSeed = "Seed";
const char* const kLargeSegmentSize = "LargeSegmentSize";
const char* const kSearchDepth = "LargeNeighborSearchDepth";
const char* const kLongBranch = "LongBranch";
const char* const kMinComponentSize = "MinComponentSize";
const char* const kMstWeights = "MstWeights";
const char* const kMaxNewEdgeFactor = "MaxNewEdgeFactor";
const char* const kPolish = "Polish";
const char* const kPeel = "PeelCreaseBoundaries";
const char* const kGapClosingFactor = "GapClosingFactor";
const char* const kMinCreaseAngle = "MinCreaseAngleDegrees";
const char* const kThreads = "Threads";
const char* const kColorBySegment = "ColorBySegment";

// The entries of the NormalEstimation enum, in the order of featurelines::NormalEstimation.
QStringList normalEstimationNames() {
  return {"1-ring PCA (paper)", "k nearest neighbours PCA", "Layer's own normals",
          "Automatic (1-ring if clean, k nearest if noisy)"};
}

featurelines::NormalEstimation normalEstimationFromIndex(int index) {
  switch (index) {
    case 0: return featurelines::NormalEstimation::one_ring_pca;
    case 1: return featurelines::NormalEstimation::knn_pca;
    case 2: return featurelines::NormalEstimation::input;
    case 3: return featurelines::NormalEstimation::automatic;
    default:
      throw featurelines::InvalidInput("unknown normal estimation " + std::to_string(index));
  }
}

int normalEstimationIndex(featurelines::NormalEstimation normals) {
  switch (normals) {
    case featurelines::NormalEstimation::one_ring_pca: return 0;
    case featurelines::NormalEstimation::knn_pca: return 1;
    case featurelines::NormalEstimation::input: return 2;
    case featurelines::NormalEstimation::automatic: return 3;
  }
  return 0;
}

// Colour of the points of small segments (the feature candidates). Large segments get
// hues between green and purple only, so this red and the lines' yellow stay distinct.
const vcg::Color4b kSmallSegmentColor(220, 0, 0, 255);
// Per-vertex colour of the "Feature lines" layer: MeshLab draws edges in a dark grey of its
// own by default, which vanishes on the points; with the layer's colour set to "Vert" (the
// wireframe tab of the layer dialog) the lines stand out from the points.
const vcg::Color4b kLineColor(255, 215, 0, 255);

// The entries of the MstWeights enum, in the order of featurelines::MstWeights.
QStringList mstWeightNames() { return {"1 / distance (paper)", "distance"}; }

featurelines::MstWeights mstWeightsFromIndex(int index) {
  switch (index) {
    case 0: return featurelines::MstWeights::reciprocal_distance;
    case 1: return featurelines::MstWeights::euclidean_distance;
    default: throw featurelines::InvalidInput("unknown MST weights " + std::to_string(index));
  }
}

int mstWeightsIndex(featurelines::MstWeights weights) {
  switch (weights) {
    case featurelines::MstWeights::reciprocal_distance: return 0;
    case featurelines::MstWeights::euclidean_distance: return 1;
  }
  return 0;
}

// A deterministic pastel-to-saturated colour per segment id: a hash of the id (so
// neighbouring ids, which are often neighbouring segments, get unrelated colours) mapped
// to hue 100..300 degrees, saturation 0.35..0.75 and value 0.80..1.00.
vcg::Color4b largeSegmentColor(featurelines::Index segment) {
  std::uint64_t h = segment + 0x9E3779B97F4A7C15ull;  // splitmix64 finaliser
  h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
  h ^= h >> 31;
  const double hue = 100.0 + 200.0 * double(h & 0xFFFF) / 65536.0;
  const double sat = 0.35 + 0.40 * double((h >> 16) & 0xFF) / 255.0;
  const double val = 0.80 + 0.20 * double((h >> 24) & 0xFF) / 255.0;
  // HSV to RGB.
  const double c = val * sat;
  const double hp = hue / 60.0;
  const double x = c * (1.0 - std::fabs(std::fmod(hp, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (int(hp)) {
    case 0: r = c; g = x; break;
    case 1: r = x; g = c; break;
    case 2: g = c; b = x; break;
    case 3: g = x; b = c; break;
    case 4: r = x; b = c; break;
    default: r = c; b = x; break;
  }
  const double m = val - c;
  auto byte = [m](double v) {
    return static_cast<unsigned char>(std::lround(std::clamp(v + m, 0.0, 1.0) * 255.0));
  };
  return vcg::Color4b(byte(r), byte(g), byte(b), 255);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

FilterFeatureLinesPlugin::FilterFeatureLinesPlugin() {
  typeList << FP_EXTRACT_FEATURE_LINES;
  for (FilterIDType id : types()) actionList << new QAction(filterName(id), this);
}

QString FilterFeatureLinesPlugin::pluginName() const { return "FilterFeatureLines"; }

QString FilterFeatureLinesPlugin::filterName(FilterIDType filter) const {
  switch (filter) {
    case FP_EXTRACT_FEATURE_LINES: return kFilterName;
  }
  assert(0);
  return {};
}

QString FilterFeatureLinesPlugin::filterInfo(FilterIDType filter) const {
  switch (filter) {
    case FP_EXTRACT_FEATURE_LINES:
      return "Extracts closed sharp feature lines from a point cloud (the current layer's "
             "vertices; faces, if any, are ignored). The points are split into segments by "
             "region growing on their normals; the small segments lie along the sharp edges. "
             "A graph of the segments is reduced to a pruned minimum spanning tree, short "
             "branches and wrong endings are removed, and the gaps are closed by growing and "
             "connecting end points. A final step that is not in the paper (<i>Polish "
             "lines</i>, on by default) moves the line vertices onto the crease, merges "
             "doubled lines and closes the remaining gaps by direction.<br>"
             "The result is a new layer <i>Feature lines</i> of vertices and edges. Optionally "
             "the input points are coloured by segment, the small segments (the feature "
             "candidates) in red. The log shows the sizes of the graphs (Table 1 of the "
             "paper) and the time of each step (Table 2).<br><br>"
             "See: <br><i>K. Demarsin et al.</i><br>"
             "<b>\"Detection of feature lines in a point cloud by combination of first order "
             "segmentation and graph theory\"</b><br>Report TW 440, October 2005.";
  }
  assert(0);
  return {};
}

MeshFilterInterface::FilterClass FilterFeatureLinesPlugin::getClass(QAction*) {
  return MeshFilterInterface::PointSet;
}

MeshFilterInterface::FILTER_ARITY FilterFeatureLinesPlugin::filterArity(QAction*) const {
  return SINGLE_MESH;
}

int FilterFeatureLinesPlugin::getRequirements(QAction*) { return MeshModel::MM_NONE; }

int FilterFeatureLinesPlugin::getPreConditions(QAction*) const {
  return MeshModel::MM_NONE;  // any layer with vertices; the filter checks the rest
}

int FilterFeatureLinesPlugin::postCondition(QAction*) const {
  // The input layer may gain per-vertex colour and quality (the segment id).
  return MeshModel::MM_VERTCOLOR | MeshModel::MM_VERTQUALITY;
}

void FilterFeatureLinesPlugin::initParameterSet(QAction* action, MeshDocument&,
                                                RichParameterList& parameters) {
  addParameters(action, parameters);
}

void FilterFeatureLinesPlugin::initParameterSet(QAction* action, MeshModel&,
                                                RichParameterList& parameters) {
  addParameters(action, parameters);
}

void FilterFeatureLinesPlugin::addParameters(QAction* action, RichParameterList& parameters) {
  switch (ID(action)) {
    case FP_EXTRACT_FEATURE_LINES: {
      // Every default is the library's. None of them is an absolute distance: the pipeline
      // works with neighbour counts, angles, segment counts and lengths relative to the
      // lines' median edge, so the defaults hold at any scale.
      const featurelines::Parameters d;
      parameters.addParam(RichInt(
          kK, d.segmentation.k, "Neighbours (k)",
          "Number of nearest neighbours from which each point's 1-ring (its ring of "
          "Delaunay neighbours) is built; at least 4. Raising it makes the 1-rings more "
          "robust to uneven sampling but is slower."));
      parameters.addParam(RichFloat(
          kAlpha, float(d.segmentation.alpha_degrees), "Max angle to neighbour (deg)",
          "Alpha: a point joins a segment only if its normal differs from its neighbour's "
          "in the segment by less than this angle. Raising it gives bigger segments that "
          "may swallow gentle creases; lowering it splits curved surfaces into more "
          "segments."));
      parameters.addParam(RichFloat(
          kBeta, float(d.segmentation.beta_degrees), "Max angle to seed (deg)",
          "Beta: a point joins a segment only if its normal differs from the segment's "
          "seed normal by less than this angle, so a segment cannot grow over a sharp edge. "
          "Raising it lets segments grow over shallower edges, which then are not found."));
      parameters.addParam(RichEnum(
          kNormals, normalEstimationIndex(d.segmentation.normals), normalEstimationNames(),
          "Normal estimation",
          "How each point's normal is estimated. 1-ring PCA (the paper) is sharpest at the "
          "edges but sensitive to noise; k nearest neighbours PCA is smoother and more "
          "robust to noise; the layer's own normals uses the normals the layer already has; "
          "automatic measures the noise and picks 1-ring PCA or k nearest neighbours PCA."));
      parameters.addParam(RichFloat(
          kNoiseThreshold, float(d.segmentation.noise_threshold), "Noise threshold",
          "For automatic normals: the noise level (plane-fit residual per neighbour "
          "distance) above which k nearest neighbours PCA is used. Raising it keeps the "
          "sharper 1-ring normals on noisier clouds."));
      parameters.addParam(RichFloat(
          kHighNoiseThreshold, float(d.segmentation.high_noise_threshold),
          "High noise threshold",
          "For automatic normals: above this noise level the normals are fitted to twice as "
          "many neighbours. Raising it keeps the sharper, smaller neighbourhoods on very "
          "noisy clouds."));
      parameters.addParam(RichInt(
          kSeed, int(d.segmentation.seed), "Random seed",
          "Seed of the random choice of region-growing seeds. The same seed gives the same "
          "result; another seed gives a slightly different segmentation."));
      parameters.addParam(RichInt(
          kLargeSegmentSize, d.graph.large_segment_size, "Large segment size (0 = auto)",
          "Segments with fewer points than this are small, i.e. feature candidates. 0 uses "
          "the paper's heuristic, the mean segment size. Raising it turns more segments into "
          "candidates: more and thicker lines."));
      parameters.addParam(RichInt(
          kSearchDepth, d.graph.large_neighbor_search_depth, "Large neighbour search depth",
          "How many steps through neighbouring small segments the search for a small "
          "segment's large neighbours may take. Raising it finds large neighbours across "
          "wider bands of small segments, so more gaps can be closed, at some risk of wrong "
          "connections."));
      parameters.addParam(RichInt(
          kLongBranch, d.graph.long_branch, "Long branch (edges)",
          "LONG_BRANCH of the paper: branches shorter than this many edges count as short "
          "and are pruned at junctions or removed as wrong endings. Raising it prunes more "
          "side branches and can remove short real lines."));
      parameters.addParam(RichInt(
          kMinComponentSize, d.graph.min_component_size, "Min line component (vertices)",
          "Connected pieces of lines with fewer vertices than this are removed as noise in "
          "the final clean-up. Raising it removes longer isolated pieces."));
      parameters.addParam(RichEnum(
          kMstWeights, mstWeightsIndex(d.graph.mst_weights), mstWeightNames(),
          "MST weights",
          "Weight of a graph edge between two small segments in the minimum spanning tree. "
          "1 / distance (the paper) keeps the gaps in the lines small so they can be closed; "
          "distance is the paper's counter-example, for comparison."));
      parameters.addParam(RichFloat(
          kMaxNewEdgeFactor, float(d.graph.max_new_edge_factor),
          "Max new edge (x median, 0 = off)",
          "When growing and connecting line ends, refuse a new edge longer than this many "
          "times the median edge length of the lines (relative, so it works at any scale). "
          "0 is the paper's rule, no limit. Lowering it stops long wrong shortcuts across "
          "the surface but may leave gaps open; raising it closes wider gaps."));
      parameters.addParam(RichBool(
          kPeel, d.segmentation.peel_crease_boundaries, "Find shallow creases (not in the paper)",
          "An extra step, not in the paper: where two smooth patches meet at a shallow crease "
          "with no feature points between them, their boundary points become feature "
          "candidates. Off gives the paper's segmentation, which misses such creases."));
      parameters.addParam(RichBool(
          kPolish, d.graph.polish, "Polish lines (not in the paper)",
          "An extra final step, not in the paper: moves the line vertices onto the crease, "
          "merges the doubled lines this makes, removes thin loops and closes the remaining "
          "gaps by direction. Off gives the paper's result as is: lines that zigzag along "
          "the band of feature points, with more gaps."));
      parameters.addParam(RichFloat(
          kGapClosingFactor, float(d.graph.gap_closing_factor),
          "Gap closing (x median, 0 = off)",
          "In the polishing step, line ends closer than this many times the median edge "
          "length of the lines (relative, so it works at any scale) are joined when the "
          "lines point at each other. Raising it closes wider gaps, at some risk of wrong "
          "joins; 0 closes no gaps. Used only when polishing is on."));
      parameters.addParam(RichFloat(
          kMinCreaseAngle, float(d.graph.min_crease_angle_degrees), "Min crease angle (deg)",
          "In the polishing step, line vertices where the surfaces on the two sides meet at "
          "less than this angle (between their normals) are dropped as lying on no sharp "
          "edge. Raising it keeps only sharper edges and removes lines on gentle creases; "
          "0 keeps all. Used only when polishing is on."));
      parameters.addParam(RichInt(
          kThreads, d.threads, "Threads (0 = all cores)",
          "Worker threads for the per-point steps; 0 uses all cores. The result does not "
          "depend on it, only the time does."));
      parameters.addParam(RichBool(
          kColorBySegment, true, "Colour points by segment",
          "Colours the input layer's points by segment (each segment its own colour, the "
          "small segments, i.e. the feature candidates, in red) and stores the segment id "
          "as vertex quality. Off leaves the input layer unchanged."));
      break;
    }
    default: assert(0);
  }
}

bool FilterFeatureLinesPlugin::applyFilter(QAction* action, MeshDocument& md,
                                           const RichParameterList& parameters,
                                           vcg::CallBackPos* cb) {
  switch (ID(action)) {
    case FP_EXTRACT_FEATURE_LINES: {
      // Nothing may escape into MeshLab: every failure becomes a failed filter.
      try {
        return extractFeatureLines(md, parameters, cb);
      } catch (const featurelines::InvalidInput& e) {
        return fail(QString("invalid input: %1").arg(e.what()));
      } catch (const featurelines::Cancelled&) {
        return fail("cancelled");
      } catch (const std::bad_alloc&) {
        return fail("out of memory");
      } catch (const std::exception& e) {
        return fail(QString("internal error: %1").arg(e.what()));
      } catch (...) {
        return fail("internal error: unknown exception");
      }
    }
    default: assert(0); return false;
  }
}

bool FilterFeatureLinesPlugin::fail(const QString& reason) {
  errorMessage = QString("%1 failed: %2").arg(kFilterName, reason);
  Log(GLLogStream::WARNING, "%s", qUtf8Printable(errorMessage));
  return false;
}

bool FilterFeatureLinesPlugin::extractFeatureLines(MeshDocument& md,
                                                   const RichParameterList& par,
                                                   vcg::CallBackPos* cb) {
  MeshModel* input = md.mm();
  if (input == nullptr) return fail("there is no current layer");

  // Parameters, one to one.
  featurelines::Parameters p;
  p.segmentation.k = par.getInt(kK);
  p.segmentation.alpha_degrees = par.getFloat(kAlpha);
  p.segmentation.beta_degrees = par.getFloat(kBeta);
  p.segmentation.normals = normalEstimationFromIndex(par.getEnum(kNormals));
  p.segmentation.noise_threshold = par.getFloat(kNoiseThreshold);
  p.segmentation.high_noise_threshold = par.getFloat(kHighNoiseThreshold);
  const int seed = par.getInt(kSeed);
  if (seed < 0) return fail("the random seed must not be negative");
  p.segmentation.seed = std::uint64_t(seed);
  p.graph.large_segment_size = par.getInt(kLargeSegmentSize);
  p.graph.large_neighbor_search_depth = par.getInt(kSearchDepth);
  p.graph.long_branch = par.getInt(kLongBranch);
  p.graph.min_component_size = par.getInt(kMinComponentSize);
  p.graph.mst_weights = mstWeightsFromIndex(par.getEnum(kMstWeights));
  p.graph.max_new_edge_factor = par.getFloat(kMaxNewEdgeFactor);
  p.graph.polish = par.getBool(kPolish);
  p.segmentation.peel_crease_boundaries = par.getBool(kPeel);
  p.graph.gap_closing_factor = par.getFloat(kGapClosingFactor);
  p.graph.min_crease_angle_degrees = par.getFloat(kMinCreaseAngle);
  p.threads = par.getInt(kThreads);
  const bool colorBySegment = par.getBool(kColorBySegment);

  // The layer's live vertices, in order; `source` remembers where each point came from.
  CMeshO& cm = input->cm;
  std::vector<featurelines::Vec3> points;
  std::vector<featurelines::Vec3> normals;
  std::vector<CMeshO::VertexPointer> source;
  points.reserve(size_t(cm.vn));
  source.reserve(size_t(cm.vn));
  const bool useNormals = p.segmentation.normals == featurelines::NormalEstimation::input;
  for (CMeshO::VertexIterator vi = cm.vert.begin(); vi != cm.vert.end(); ++vi) {
    if (vi->IsD()) continue;
    points.emplace_back(float(vi->P()[0]), float(vi->P()[1]), float(vi->P()[2]));
    if (useNormals) {
      // CMeshO always has a normal slot; a layer read without normals holds zeros there.
      const featurelines::Vec3 n(float(vi->N()[0]), float(vi->N()[1]), float(vi->N()[2]));
      if (!(n.sqrnorm() > 0.0f))
        return fail("'Layer's own normals' was chosen but the layer has no per-vertex "
                    "normals (some are zero)");
      normals.push_back(n);
    }
    source.push_back(&*vi);
  }
  if (points.empty())
    return fail(QString("the layer '%1' has no vertices").arg(input->label()));
  Log("%s: %zu points from layer '%s'", kFilterName, points.size(),
      qUtf8Printable(input->label()));

  // MeshLab's GUI callback pumps the Qt event loop, so it is called from this thread only.
  const std::thread::id caller = std::this_thread::get_id();
  const featurelines::Progress progress = [cb, caller](double fraction, const char* step) {
    if (cb != nullptr && std::this_thread::get_id() == caller)
      cb(int(std::clamp(fraction, 0.0, 1.0) * 100.0), step != nullptr ? step : "");
    return true;  // MeshLab 2020.09 has no way to cancel a filter
  };

  const featurelines::Result result = featurelines::extract_feature_lines(
      points, p, progress, useNormals ? &normals : nullptr);

  // Check what is about to be published before anything is changed.
  if (result.segment_of_point.size() != points.size())
    return fail("internal error: the result has no segment for some points");
  const featurelines::LineMesh& lines = result.lines;
  for (auto eh : lines.edges()) {
    const auto h = lines.halfedge_handle(eh, 0);
    const int a = lines.from_vertex_handle(h).idx(), b = lines.to_vertex_handle(h).idx();
    if (a < 0 || b < 0 || size_t(a) >= lines.n_vertices() || size_t(b) >= lines.n_vertices())
      return fail("internal error: a line edge has an invalid vertex");
  }
  if (result.line_vertex_crease_angle.size() != lines.n_vertices())
    return fail("internal error: the result has no crease angle for some line vertices");
  for (featurelines::Index s : result.segment_of_point)
    if (s >= result.segment_is_large.size())
      return fail("internal error: a point's segment id is out of range");

  // Success: from here on nothing throws except allocation, and the new layer is the last
  // thing made, so a failure cannot leave a half-built layer behind.
  if (colorBySegment) {
    input->updateDataMask(MeshModel::MM_VERTCOLOR | MeshModel::MM_VERTQUALITY);
    for (size_t i = 0; i < source.size(); ++i) {
      const featurelines::Index s = result.segment_of_point[i];
      source[i]->C() = result.segment_is_large[s] ? largeSegmentColor(s) : kSmallSegmentColor;
      source[i]->Q() = CMeshO::VertexType::QualityType(s);
    }
  }

  MeshModel* out = md.addNewMesh("", kLayerName, false);
  // The crease angle (degrees) of every line vertex is its quality: colour or select the
  // lines by sharpness with MeshLab's quality filters.
  out->updateDataMask(MeshModel::MM_VERTCOLOR | MeshModel::MM_VERTQUALITY);
  CMeshO& lm = out->cm;
  if (lines.n_vertices() > 0) {
    auto v = vcg::tri::Allocator<CMeshO>::AddVertices(lm, lines.n_vertices());
    for (auto vh : lines.vertices()) {
      const auto& q = lines.point(vh);
      v[vh.idx()].P() = Point3m(Scalarm(q[0]), Scalarm(q[1]), Scalarm(q[2]));
      v[vh.idx()].C() = kLineColor;
      v[vh.idx()].Q() = CMeshO::VertexType::QualityType(result.line_vertex_crease_angle[size_t(vh.idx())]);
    }
  }
  if (lines.n_edges() > 0) {
    auto e = vcg::tri::Allocator<CMeshO>::AddEdges(lm, lines.n_edges());
    for (auto eh : lines.edges()) {
      const auto h = lines.halfedge_handle(eh, 0);
      e[eh.idx()].V(0) = &lm.vert[size_t(lines.from_vertex_handle(h).idx())];
      e[eh.idx()].V(1) = &lm.vert[size_t(lines.to_vertex_handle(h).idx())];
    }
  }
  vcg::tri::UpdateBounding<CMeshO>::Box(lm);

  const featurelines::Report& r = result.report;
  Log("%s: %zu segments, %zu small (threshold %zu points); %zu line vertices, %zu line "
      "edges in layer '%s'",
      kFilterName, r.segment_count, r.small_segment_count, r.large_segment_size,
      size_t(lines.n_vertices()), size_t(lines.n_edges()), kLayerName);
  if (lines.n_edges() == 0) Log("%s: no feature lines were found", kFilterName);
  for (const std::string& line : ::lines(featurelines::format_table1(r)))
    Log("%s", line.c_str());
  for (const std::string& line : ::lines(featurelines::format_table2(r)))
    Log("%s", line.c_str());
  if (cb != nullptr) cb(100, "Feature lines done");
  return true;
}

MESHLAB_PLUGIN_NAME_EXPORTER(FilterFeatureLinesPlugin)
