// MeshLab 2020.09 filter plugin around featurelines::extract_feature_lines. See the header.
//
// What this file does, and nothing more: declare the parameters (from the library's
// parameter table, through filter_definition.h), copy them into featurelines::Parameters, convert the layer's vertices, map the
// progress callback, turn exceptions into a failed filter, and publish the result as a new
// edge layer plus per-point colours. The algorithm is entirely in the library.

#include "filter_featurelines.h"

#include "filter_definition.h"

#include <featurelines/errors.h>
#include <featurelines/io.h>
#include <featurelines/parameter_table.h>
#include <featurelines/pipeline.h>

#include <vcg/complex/algorithms/update/bounding.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <new>
#include <cstdio>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

namespace fl = featurelines;
using fl::meshlab::FilterVariant;

FilterVariant variantOf(int id) {
  return id == FilterFeatureLinesPlugin::FP_EXTRACT_FEATURE_LINES ? FilterVariant::basic
                                                                   : FilterVariant::all_parameters;
}

// Colour of the points of small segments (the feature candidates). Large segments get
// hues between green and purple only, so this red and the lines' yellow stay distinct.
const vcg::Color4b kSmallSegmentColor(220, 0, 0, 255);
// Per-vertex colour of the "Feature lines" layer: MeshLab draws edges in a dark grey of its
// own by default, which vanishes on the points; with the layer's colour set to "Vert" (the
// wireframe tab of the layer dialog) the lines stand out from the points.
// By crease angle: yellow for shallow creases (20 degrees) to orange-red for right angles
// and sharper, so that the sharpness shows at once; the angle itself is the quality.
vcg::Color4b lineColor(float crease_angle_degrees) {
  const float t = std::min(1.0f, std::max(0.0f, (crease_angle_degrees - 20.0f) / 70.0f));
  return vcg::Color4b(255, static_cast<unsigned char>(230.0f - 160.0f * t), 0, 255);
}

// A deterministic pastel-to-saturated colour per segment id: the library's hash of the id
// (so neighbouring ids, which are often neighbouring segments, get unrelated colours)
// mapped to hue 100..300 degrees, saturation 0.35..0.75 and value 0.80..1.00.
vcg::Color4b largeSegmentColor(featurelines::Index segment) {
  const std::uint64_t h = featurelines::segment_hash(segment);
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

// Tables 1 and 2 for MeshLab's log, one value per line: the log is HTML in a proportional
// font that collapses runs of spaces, so the aligned columns of format_table1/2 would not
// line up there.
std::vector<std::string> reportLines(const fl::Report& r) {
  std::vector<std::string> out;
  char line[200];
  std::snprintf(line, sizeof line,
                "Table 1, graph sizes (%zu points, %zu segments, %zu small; large >= %zu "
                "points; normals: %s):",
                r.point_count, r.segment_count, r.small_segment_count, r.large_segment_size,
                r.normals);
  out.push_back(line);
  const std::pair<const char*, fl::GraphSize> graphs[] = {
      {"G_all", r.g_all},
      {"G_large_neighbors", r.g_large_neighbors},
      {"G_pruned_mst", r.g_pruned_mst},
      {"G_pruned_branches", r.g_pruned_branches},
      {"G_grown^1 (wrong endings removed)", r.g_grown_wrong_endings},
      {"G_grown^2 (grown and connected)", r.g_grown},
      {"G_clean", r.g_clean},
      {"G_final (ours: polished)", r.g_polished}};
  for (const auto& [name, size] : graphs) {
    std::snprintf(line, sizeof line, "  %s: %zu vertices, %zu edges", name, size.vertices,
                  size.edges);
    out.push_back(line);
  }
  const std::pair<const char*, double> steps[] = {
      {"first-order segmentation", r.seconds_segmentation},
      {"G_all and G_large_neighbors", r.seconds_g_all},
      {"G_pruned_mst", r.seconds_pruned_mst},
      {"G_pruned_branches", r.seconds_pruned_branches},
      {"removal of wrong endings", r.seconds_wrong_endings},
      {"grow and connect", r.seconds_grow_connect},
      {"G_clean", r.seconds_clean},
      {"polishing (ours)", r.seconds_polish}};
  double total = 0;
  for (const auto& step : steps) total += step.second;
  std::snprintf(line, sizeof line, "Table 2, time per step (%.3f s in all):", total);
  out.push_back(line);
  for (const auto& [name, seconds] : steps) {
    std::snprintf(line, sizeof line, "  %s: %.3f s", name, seconds);
    out.push_back(line);
  }
  return out;
}

}  // namespace

FilterFeatureLinesPlugin::FilterFeatureLinesPlugin() {
  typeList << FP_EXTRACT_FEATURE_LINES << FP_EXTRACT_FEATURE_LINES_ALL_PARAMETERS;
  for (FilterIDType id : types()) actionList << new QAction(filterName(id), this);
}

QString FilterFeatureLinesPlugin::pluginName() const { return "FilterFeatureLines"; }

QString FilterFeatureLinesPlugin::filterName(FilterIDType filter) const {
  return fl::meshlab::filter_name(variantOf(filter));
}

QString FilterFeatureLinesPlugin::filterInfo(FilterIDType filter) const {
  if (variantOf(filter) == FilterVariant::all_parameters)
    return fl::meshlab::filter_info(FilterVariant::all_parameters);
  return QString(fl::meshlab::filter_info(FilterVariant::basic)) +
         "<br>See: <i>K. Demarsin et al.</i>, <b>\"Detection of feature lines in a point cloud "
         "by combination of first order segmentation and graph theory\"</b>, Report TW 440, "
         "October 2005.";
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
  const fl::Parameters defaults;
  for (const fl::ParameterDescriptor* d : fl::meshlab::filter_parameters(variantOf(ID(action)))) {
    const double value = d->get(defaults);
    switch (d->kind) {
      case fl::ParameterKind::integer:
        parameters.addParam(RichInt(d->meshlab_name, int(value), d->label, d->tooltip));
        break;
      case fl::ParameterKind::real:
        parameters.addParam(RichFloat(d->meshlab_name, float(value), d->label, d->tooltip));
        break;
      case fl::ParameterKind::boolean:
        parameters.addParam(RichBool(d->meshlab_name, value != 0, d->label, d->tooltip));
        break;
      case fl::ParameterKind::choice: {
        QStringList labels;
        for (const fl::ParameterChoice& c : d->choices) labels << c.label;
        parameters.addParam(RichEnum(d->meshlab_name, int(value), labels, d->label, d->tooltip));
        break;
      }
    }
  }
  using Colour = fl::meshlab::ColorBySegmentParameter;
  parameters.addParam(RichBool(Colour::name, Colour::default_value, Colour::label, Colour::tooltip));
  using Paper = fl::meshlab::PaperMethodParameter;
  parameters.addParam(RichBool(Paper::name, Paper::default_value, Paper::label, Paper::tooltip));
}

bool FilterFeatureLinesPlugin::applyFilter(QAction* action, MeshDocument& md,
                                           const RichParameterList& parameters,
                                           vcg::CallBackPos* cb) {
  // Nothing may escape into MeshLab: every failure becomes a failed filter.
  try {
    return extractFeatureLines(action, md, parameters, cb);
  } catch (const featurelines::InvalidInput& e) {
    return fail(action, QString("invalid input: %1").arg(e.what()));
  } catch (const featurelines::Cancelled&) {
    return fail(action, "cancelled");
  } catch (const std::bad_alloc&) {
    return fail(action, "out of memory");
  } catch (const std::exception& e) {
    return fail(action, QString("internal error: %1").arg(e.what()));
  } catch (...) {
    return fail(action, "internal error: unknown exception");
  }
}

bool FilterFeatureLinesPlugin::fail(QAction* action, const QString& reason) {
  errorMessage = QString("%1 failed: %2").arg(filterName(ID(action)), reason);
  Log(GLLogStream::WARNING, "%s", qUtf8Printable(errorMessage));
  return false;
}

bool FilterFeatureLinesPlugin::extractFeatureLines(QAction* action, MeshDocument& md,
                                                   const RichParameterList& par,
                                                   vcg::CallBackPos* cb) {
  const QString filter = filterName(ID(action));
  const char* const kLayerName = fl::meshlab::line_layer_name();
  MeshModel* input = md.mm();
  if (input == nullptr) return fail(action, "there is no current layer");

  // The dialog's values, each checked against the table's range under the label the user
  // sees; the parameters the filter does not show keep the library's defaults (or the
  // paper's preset, filter_run_parameters).
  std::vector<double> values;
  for (const fl::ParameterDescriptor* d : fl::meshlab::filter_parameters(variantOf(ID(action)))) {
    const QString name = d->meshlab_name;
    switch (d->kind) {
      case fl::ParameterKind::integer: values.push_back(par.getInt(name)); break;
      case fl::ParameterKind::real: values.push_back(par.getFloat(name)); break;
      case fl::ParameterKind::boolean: values.push_back(par.getBool(name) ? 1 : 0); break;
      case fl::ParameterKind::choice: values.push_back(par.getEnum(name)); break;
    }
  }
  const featurelines::Parameters p = fl::meshlab::filter_run_parameters(
      variantOf(ID(action)), par.getBool(fl::meshlab::PaperMethodParameter::name), values);
  const bool colorBySegment = par.getBool(fl::meshlab::ColorBySegmentParameter::name);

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
        return fail(action, "'Layer's own normals' was chosen but the layer has no per-vertex "
                    "normals (some are zero)");
      normals.push_back(n);
    }
    source.push_back(&*vi);
  }
  if (points.empty())
    return fail(action, QString("the layer '%1' has no vertices").arg(input->label()));
  Log("%s: %zu points from layer '%s'", qUtf8Printable(filter), points.size(),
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
    return fail(action, "internal error: the result has no segment for some points");
  const featurelines::LineMesh& lines = result.lines;
  for (auto eh : lines.edges()) {
    const auto h = lines.halfedge_handle(eh, 0);
    const int a = lines.from_vertex_handle(h).idx(), b = lines.to_vertex_handle(h).idx();
    if (a < 0 || b < 0 || size_t(a) >= lines.n_vertices() || size_t(b) >= lines.n_vertices())
      return fail(action, "internal error: a line edge has an invalid vertex");
  }
  if (result.line_vertex_crease_angle.size() != lines.n_vertices())
    return fail(action, "internal error: the result has no crease angle for some line vertices");
  for (featurelines::Index s : result.segment_of_point)
    if (s >= result.segment_is_large.size())
      return fail(action, "internal error: a point's segment id is out of range");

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
      const float angle = result.line_vertex_crease_angle[size_t(vh.idx())];
      v[vh.idx()].C() = lineColor(angle);
      v[vh.idx()].Q() = CMeshO::VertexType::QualityType(angle);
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
      qUtf8Printable(filter), r.segment_count, r.small_segment_count, r.large_segment_size,
      size_t(lines.n_vertices()), size_t(lines.n_edges()), kLayerName);
  if (lines.n_edges() == 0) Log("%s: no feature lines were found", qUtf8Printable(filter));
  for (const std::string& line : reportLines(r)) Log("%s", line.c_str());
  if (cb != nullptr) cb(100, "Feature lines done");
  return true;
}

MESHLAB_PLUGIN_NAME_EXPORTER(FilterFeatureLinesPlugin)
