// The quality benchmark (issue 4): our feature lines and two peers, side by side on the
// same clouds, scored the same way. Writes bench/results/quality.md and quality.csv (and
// quality_grid.csv, every peer setting on every cloud) when given --out.
//
// How: each case is sampled (seeded) at each size and noise level; our pipeline runs once
// per cloud with the given Parameters; each peer runs over a small grid of settings (radii
// relative to the spacing, thresholds), its expensive part computed once per radius and
// the thresholds swept on it. Afterwards, per peer: its documented example setting, its best
// single setting over all clouds of the run, and its best setting per cloud (an oracle).
#include "cases.h"
#include "degrade.h"
#include "peers.h"
#include "scoring.h"

#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/parameter_table.h"
#include "featurelines/pipeline.h"
#include "featurelines/tools/evaluation.h"
#include "featurelines/tools/sampling.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#ifndef FEATURELINES_DATA_DIR
#define FEATURELINES_DATA_DIR "../shared/data"
#endif

namespace fl = featurelines;
namespace tools = featurelines::tools;
namespace bench = featurelines::bench;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fixed(double v, int digits = 3) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string list(const std::vector<double>& values, int digits = 2) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ", ") + fixed(v, digits);
  return out;
}

// ---------------------------------------------------------------------------------------
// Options.

struct Options {
  std::vector<std::string> cases;                         // empty: all
  std::vector<double> noise{0.0, 0.001, 0.002, 0.005};    // fractions of the diagonal
  std::size_t size = 20000;
  bool extra_sizes = true;                                // fandisk at 5k and 100k, clean
  bool vcm = true, pca = true;
  std::string out;                                        // empty: print only
  std::string lines_dir;                                  // empty: our lines not kept
  std::string data = FEATURELINES_DATA_DIR;
  std::string label;
  fl::Parameters params;
  std::vector<std::string> param_changes;                 // as given, for the report
  bool degradations = false;                              // the scan suite (issue 12)
  std::vector<bench::Degradation> degradation_classes = bench::all_degradations();
  bool real_scans = false;                                // the truth-free checks
};

const char* kUsage = R"(usage: featurelines_quality [options]
  --cases a,b,...     cases to run (default: all; --list shows them)
  --noise p,q,...     noise levels in PERCENT of the bounding-box diagonal
                      (default 0,0.1,0.2,0.5)
  --size N            points per sampled cloud (default 20000)
  --no-extra-sizes    skip fandisk at 5k and 100k points
  --peers vcm,pca     peers to run: vcm, pca, both (default) or none
  --out DIR           write DIR/quality.md, quality.csv and, with a peer,
                      quality_grid.csv (without it, the summary is printed only)
  --lines-dir DIR     write our lines of every cloud to DIR/CASE_POINTS_NOISE.obj (to
                      compare runs byte for byte, e.g. --threads 1 against --threads 2)
                      and the cloud beside them as CASE_POINTS_NOISE.xyz
  --data DIR          the shared models (default: the FEATURELINES_DATA_DIR of the build)
  --label TEXT        a tag written into every CSV row (for scripted sweeps)
  --list              list the cases and exit
 Our parameters (defaults: those of the library), the flags of the featurelines program
 (featurelines --help) or the field names, as "--key value", "--key=value" or inside
 --params; booleans take 0/1 (or --no-key):
  --params "k=15,alpha=10,..."   keys without "--", comma- or space-separated
)";

std::vector<std::string> split(const std::string& s, const std::string& seps) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (seps.find(c) != std::string::npos) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// The keys are those of the library's parameter table (parameter_table.h): the program's
// flags without "--", or the field names; '-' and '_' are the same.
void set_parameter(fl::Parameters& p, const std::string& key, const std::string& value) {
  const fl::ParameterDescriptor* d = fl::find_parameter(key);
  if (d == nullptr) throw std::invalid_argument("unknown parameter '" + key + "'");
  d->set(p, fl::parse_parameter_value(*d, value, key));
}

Options parse(int argc, char** argv) {
  Options o;
  const auto need = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      for (const fl::ParameterDescriptor& d : fl::parameter_table())
        std::cout << "  --" << d.flag << " " << (d.value_name ? d.value_name : d.kind == fl::ParameterKind::boolean ? "0|1" : "NAME")
                  << "  (" << fl::format_parameter_range(d) << ")\n";
      std::exit(0);
    } else if (a == "--list") {
      for (const auto& n : bench::all_case_names()) std::cout << n << "\n";
      std::exit(0);
    } else if (a == "--degradations") {
      o.degradations = true;
      if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
        o.degradation_classes.clear();
        for (const auto& name : split(argv[++i], ",")) {
          bool found = false;
          for (auto d : bench::all_degradations())
            if (name == bench::degradation_name(d) ||
                std::string(bench::degradation_name(d)).rfind(name, 0) == 0) {
              o.degradation_classes.push_back(d);
              found = true;
              break;
            }
          if (!found) throw std::invalid_argument("unknown degradation '" + name + "'");
        }
      }
    } else if (a == "--real-scans") {
      o.real_scans = true;
    } else if (a == "--cases") {
      o.cases = split(need(i), ",");
    } else if (a == "--noise") {
      o.noise.clear();
      for (const auto& v : split(need(i), ",")) o.noise.push_back(std::stod(v) / 100.0);
    } else if (a == "--size") {
      o.size = std::stoul(need(i));
    } else if (a == "--no-extra-sizes") {
      o.extra_sizes = false;
    } else if (a == "--peers") {
      const auto v = split(need(i), ",");
      o.vcm = std::find(v.begin(), v.end(), "vcm") != v.end() ||
              std::find(v.begin(), v.end(), "both") != v.end();
      o.pca = std::find(v.begin(), v.end(), "pca") != v.end() ||
              std::find(v.begin(), v.end(), "both") != v.end();
    } else if (a == "--out") {
      o.out = need(i);
    } else if (a == "--lines-dir") {
      o.lines_dir = need(i);
    } else if (a == "--data") {
      o.data = need(i);
    } else if (a == "--label") {
      o.label = need(i);
    } else if (a == "--params") {
      for (const auto& kv : split(need(i), ", ")) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos) throw std::invalid_argument("--params wants key=value, got '" + kv + "'");
        set_parameter(o.params, kv.substr(0, eq), kv.substr(eq + 1));
        o.param_changes.push_back(kv);
      }
    } else if (const fl::ParameterDescriptor* d = fl::find_parameter(a.substr(std::min<std::size_t>(a.size(), 5)));
               a.rfind("--no-", 0) == 0 && d != nullptr && d->kind == fl::ParameterKind::boolean) {
      d->set(o.params, 0);
      o.param_changes.push_back(a.substr(5) + "=0");
    } else if (a.rfind("--", 0) == 0) {
      // One of our parameters, "--key value" or "--key=value".
      const auto eq = a.find('=');
      const std::string key = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
      const std::string value = eq == std::string::npos ? need(i) : a.substr(eq + 1);
      set_parameter(o.params, key, value);
      o.param_changes.push_back(key + "=" + value);
    } else {
      throw std::invalid_argument("unknown argument '" + a + "'");
    }
  }
  return o;
}

std::string describe(const fl::Parameters& p) {
  std::string text;
  for (const fl::ParameterDescriptor& d : fl::parameter_table())
    text += (text.empty() ? "" : ", ") + std::string(d.flag) + "=" +
            fl::format_parameter_value(d, d.get(p));
  return text;
}

// ---------------------------------------------------------------------------------------
// The peers' grids. Radii are multiples of the cloud's spacing.

struct VcmGrid {
  // CGAL's edges_example.cpp: R = 0.2, r = 0.1, threshold 0.16, on data/fandisk.off (the
  // fandisk mesh's 6475 vertices, the same model as fandisk_pmp.off). In units of that
  // cloud's spacing sqrt(area / 6475): computed in make_vcm_grid.
  double example_a = 0, example_b = 0;
  double example_threshold = 0.16;
  std::vector<double> a, b;  // offset / spacing, convolution / spacing
  // The ratio lambda1 / trace is at most 1/2.
  std::vector<double> thresholds{0.01, 0.02, 0.03, 0.05, 0.07, 0.10, 0.13, 0.16, 0.20, 0.25, 0.30, 0.35, 0.40};
  std::size_t example_ia = 2, example_ib = 2;  // the example's place in the grid
  std::size_t size() const { return a.size() * b.size() * thresholds.size(); }
  std::size_t index(std::size_t ia, std::size_t ib, std::size_t it) const {
    return (ia * b.size() + ib) * thresholds.size() + it;
  }
  std::size_t example_index() const {
    const auto it = std::find(thresholds.begin(), thresholds.end(), example_threshold) - thresholds.begin();
    return index(example_ia, example_ib, static_cast<std::size_t>(it));
  }
  // Whether setting i lies on the border of the grid in a (a) or the threshold, where a
  // wider grid might do better (b starts at 0, the border of its range).
  bool on_border(std::size_t i) const {
    const std::size_t it = i % thresholds.size(), ia = i / thresholds.size() / b.size(),
                      ib = (i / thresholds.size()) % b.size();
    return it == 0 || it + 1 == thresholds.size() || ia == 0 || ia + 1 == a.size() ||
           ib + 1 == b.size();
  }
  std::string setting(std::size_t i) const {
    const std::size_t it = i % thresholds.size(), ib = (i / thresholds.size()) % b.size(),
                      ia = i / thresholds.size() / b.size();
    std::ostringstream s;
    s << std::setprecision(3) << "R=" << a[ia] << "s r=" << b[ib] << "s t=" << thresholds[it];
    return s.str();
  }
};

VcmGrid make_vcm_grid(const std::string& data_dir) {
  VcmGrid g;
  const tools::TriangleMesh fandisk = tools::read_triangle_mesh(data_dir + "/fandisk_pmp.off");
  const double example_spacing = std::sqrt(tools::surface_area(fandisk) / fandisk.vertices.size());
  g.example_a = 0.2 / example_spacing;
  g.example_b = 0.1 / example_spacing;
  g.a = {0.25 * g.example_a, 0.5 * g.example_a, g.example_a, 2 * g.example_a};
  g.b = {0.0, 0.5 * g.example_b, g.example_b, 2 * g.example_b, 4 * g.example_b};
  return g;
}

struct PcaGrid {
  // Pauly et al. 2003 classify over several neighbourhood sizes and give no single-scale
  // default; the "example" is our reading of a typical single scale: k = 16, sigma > 0.05.
  std::vector<int> k{8, 12, 16, 24, 32, 48, 64, 96};
  std::vector<double> thresholds{0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.08, 0.10, 0.13, 0.16};
  int example_k = 16;
  double example_threshold = 0.05;
  std::size_t size() const { return k.size() * thresholds.size(); }
  std::size_t index(std::size_t ik, std::size_t it) const { return ik * thresholds.size() + it; }
  std::size_t example_index() const {
    const auto ik = std::find(k.begin(), k.end(), example_k) - k.begin();
    const auto it = std::find(thresholds.begin(), thresholds.end(), example_threshold) - thresholds.begin();
    return index(static_cast<std::size_t>(ik), static_cast<std::size_t>(it));
  }
  bool on_border(std::size_t i) const {
    const std::size_t ik = i / thresholds.size(), it = i % thresholds.size();
    return ik == 0 || ik + 1 == k.size() || it == 0 || it + 1 == thresholds.size();
  }
  std::string setting(std::size_t i) const {
    std::ostringstream s;
    s << "k=" << k[i / thresholds.size()] << " t=" << thresholds[i % thresholds.size()];
    return s.str();
  }
};

// ---------------------------------------------------------------------------------------
// Results.

struct Run {
  tools::Score score;
  std::size_t output = 0;  ///< line vertices (ours) or flagged points (peers)
  double seconds = 0;
  std::size_t loops_closed = 0;
  bool failed = false;
  std::string error;
};

struct CloudResult {
  std::size_t case_index = 0, size = 0;
  double noise = 0, spacing = 0, tau = 0;
  bool main_suite = true;
  std::size_t loops_total = 0;
  bool point_truth = false;
  std::string set;                 ///< the case's set: prismatic, curved, smooth
  double length_per_diagonal = 0;  ///< ours: total line length / bounding-box diagonal
  Run ours;
  std::size_t ours_vertices = 0, ours_edges = 0;
  std::vector<Run> vcm, pca;  // one per grid setting
  std::size_t vcm_check_mismatches = 0;
};

tools::Score score_output(const bench::Case& c, const std::vector<fl::Vec3>& flagged, double tau) {
  if (flagged.empty()) return {};
  if (!c.truth_points.empty()) return bench::score_against_points(flagged, c.truth_points, tau);
  return tools::score_points(flagged, c.truth, tau);
}

CloudResult run_cloud(const bench::Case& c, const bench::Cloud& cloud, const Options& o,
                      const VcmGrid& vg, const PcaGrid& pg) {
  CloudResult r;
  r.case_index = cloud.case_index;
  r.size = cloud.size;
  r.noise = cloud.noise;
  r.spacing = cloud.spacing;
  r.tau = cloud.tau;
  r.main_suite = cloud.main_suite;
  r.loops_total = c.closed_loops.size();
  r.point_truth = !c.truth_points.empty();
  r.set = c.set;

  // Ours.
  try {
    const auto t0 = Clock::now();
    const fl::Result res = fl::extract_feature_lines(cloud.points, o.params);
    r.ours.seconds = since(t0);
    r.ours_vertices = res.lines.n_vertices();
    r.ours.output = r.ours_vertices;
    r.ours_edges = res.lines.n_edges();
    if (!o.lines_dir.empty()) {
      std::filesystem::create_directories(o.lines_dir);
      std::ostringstream name;
      name << o.lines_dir << "/" << c.name << "_" << cloud.size << "_" << cloud.noise * 100
           << ".obj";
      fl::write_lines_obj(name.str(), res.lines);
      // The cloud beside its lines (for pictures: scripts/render_lines.py).
      std::ofstream xyz(name.str().substr(0, name.str().size() - 4) + ".xyz");
      for (const fl::Vec3& p : cloud.points) xyz << p[0] << " " << p[1] << " " << p[2] << "\n";
      // And the truth, as OBJ lines (its segments unjoined).
      std::ofstream truth(o.lines_dir + "/" + c.name + "_truth.obj");
      for (const auto& s : c.truth)
        truth << "v " << s.a[0] << " " << s.a[1] << " " << s.a[2] << "\nv " << s.b[0] << " "
              << s.b[1] << " " << s.b[2] << "\nl -2 -1\n";
    }
    double length = 0;
    for (auto e : res.lines.edges())
      length += (res.lines.point(res.lines.to_vertex_handle(res.lines.halfedge_handle(e, 0))) -
                 res.lines.point(res.lines.from_vertex_handle(res.lines.halfedge_handle(e, 0))))
                    .norm();
    const double diagonal = tools::bounding_box_diagonal(
        c.mesh.vertices.empty() ? cloud.points : c.mesh.vertices);
    r.length_per_diagonal = diagonal > 0 ? length / diagonal : 0;
    if (c.set == "smooth") {
      // No truth: the score stays 0; the line length is the measure.
    } else if (r.point_truth) {
      r.ours.score = bench::score_lines_against_points(res.lines, c.truth_points, cloud.tau);
    } else {
      r.ours.score = tools::score_lines(res.lines, c.truth, cloud.tau);
      if (!c.closed_loops.empty())
        r.ours.loops_closed = tools::closed_loops_recovered(res.lines, c.closed_loops, cloud.tau);
    }
  } catch (const std::exception& e) {
    r.ours.failed = true;
    r.ours.error = e.what();
  }

  // VCM: one offset per R, one convolution per (R, r), every threshold on the ratio.
  if (o.vcm && bench::vcm::available()) {
    r.vcm.assign(vg.size(), Run{});
    for (std::size_t ia = 0; ia < vg.a.size(); ++ia) {
      double t_offset = 0;
      const auto base = bench::vcm::offset(cloud.points, vg.a[ia] * cloud.spacing, t_offset);
      for (std::size_t ib = 0; ib < vg.b.size(); ++ib) {
        double t_conv = 0, t_ratio = 0, t_flag = 0;
        auto cov = bench::vcm::convolve(cloud.points, base, vg.b[ib] * cloud.spacing, t_conv);
        const auto ratio = bench::vcm::edge_ratio(cov, t_ratio);
        // CGAL's own test, at the example threshold: times the thresholding step and
        // checks that the ratio sweep flags exactly what vcm_is_on_feature_edge flags.
        const auto flags = bench::vcm::on_feature_edge(cov, vg.example_threshold, t_flag);
        for (std::size_t i = 0; i < flags.size(); ++i)
          r.vcm_check_mismatches += (flags[i] != 0) != (ratio[i] >= vg.example_threshold);
        std::size_t last_count = SIZE_MAX;
        tools::Score last;
        for (std::size_t it = 0; it < vg.thresholds.size(); ++it) {
          const auto flagged = bench::points_above(cloud.points, ratio, vg.thresholds[it], true);
          // Thresholds give nested sets: the same count is the same set.
          if (flagged.size() != last_count) last = score_output(c, flagged, cloud.tau);
          last_count = flagged.size();
          Run& run = r.vcm[vg.index(ia, ib, it)];
          run.score = last;
          run.output = flagged.size();
          run.seconds = t_offset + t_conv + t_flag;
        }
      }
    }
  }

  // PCA surface variation: one covariance pass per k, every threshold on sigma.
  if (o.pca) {
    r.pca.assign(pg.size(), Run{});
    for (std::size_t ik = 0; ik < pg.k.size(); ++ik) {
      double t_sigma = 0;
      const auto sigma = bench::surface_variation(cloud.points, pg.k[ik], t_sigma);
      std::size_t last_count = SIZE_MAX;
      tools::Score last;
      for (std::size_t it = 0; it < pg.thresholds.size(); ++it) {
        const auto t0 = Clock::now();
        const auto flagged = bench::points_above(cloud.points, sigma, pg.thresholds[it], false);
        const double t_flag = since(t0);
        if (flagged.size() != last_count) last = score_output(c, flagged, cloud.tau);
        last_count = flagged.size();
        Run& run = r.pca[pg.index(ik, it)];
        run.score = last;
        run.output = flagged.size();
        run.seconds = t_sigma + t_flag;
      }
    }
  }
  return r;
}

// Sanity check of the truth and the scorer: the truth segments themselves as the output
// must score F1 = 1 and close every true closed loop.
std::string truth_self_check(const bench::Case& c, std::size_t size) {
  if (c.truth.empty()) return "";
  fl::LineMesh lines;
  std::map<std::array<float, 3>, fl::LineMesh::VertexHandle> handle;
  const auto vertex = [&](const fl::Vec3& p) {
    auto [it, inserted] = handle.emplace(std::array<float, 3>{p[0], p[1], p[2]}, fl::LineMesh::VertexHandle());
    if (inserted) it->second = lines.add_vertex(p);
    return it->second;
  };
  for (const auto& s : c.truth) {
    const auto a = vertex(s.a), b = vertex(s.b);
    if (a != b) lines.new_edge(a, b);
  }
  const double tau = 2 * std::sqrt(c.area / size);
  const tools::Score s = tools::score_lines(lines, c.truth, tau);
  std::ostringstream out;
  out << "truth as output: F1 " << fixed(s.f1) << ", closed loops "
      << tools::closed_loops_recovered(lines, c.closed_loops, tau) << "/" << c.closed_loops.size();
  // Name the loops the truth itself does not close (a flaw of the loop truth or the test).
  for (std::size_t i = 0; i < c.closed_loops.size(); ++i)
    if (tools::closed_loops_recovered(lines, {c.closed_loops[i]}, tau) == 0) {
      const auto& loop = c.closed_loops[i];
      double length = 0;
      for (std::size_t j = 1; j < loop.size(); ++j) length += (loop[j] - loop[j - 1]).norm();
      out << " [loop " << i << " not closed: " << loop.size() - 1 << " edges, length "
          << fixed(length) << ", from (" << loop[0][0] << " " << loop[0][1] << " " << loop[0][2] << ")]";
    }
  return out.str();
}

// ---------------------------------------------------------------------------------------
// Aggregation.

// The setting with the best mean F1 over the clouds of one set (each set has its own: the
// curved set must not move the prismatic set's figures).
std::size_t best_single(const std::vector<CloudResult>& results, bool vcm, const std::string& set) {
  const std::size_t n = vcm ? results.front().vcm.size() : results.front().pca.size();
  std::size_t best = 0;
  double best_mean = -1;
  for (std::size_t s = 0; s < n; ++s) {
    double sum = 0;
    for (const auto& r : results)
      if (r.set == set) sum += (vcm ? r.vcm : r.pca)[s].score.f1;
    if (sum > best_mean + 1e-12) {
      best_mean = sum;
      best = s;
    }
  }
  return best;
}

std::size_t oracle(const std::vector<Run>& runs) {
  std::size_t best = 0;
  for (std::size_t s = 1; s < runs.size(); ++s)
    if (runs[s].score.f1 > runs[best].score.f1 + 1e-12) best = s;
  return best;
}

// One row of a per-cloud table.
struct Row {
  std::string method, setting;
  Run run;
  bool lines = false;  // ours: topology and loops apply
};

std::string pct(double noise) {
  std::ostringstream s;
  s << noise * 100 << "%";
  return s.str();
}

struct Columns {
  bool vcm = false, pca = false;
};

// Mean of f over a set of clouds.
template <class F>
double mean_of(const std::vector<const CloudResult*>& set, F f) {
  if (set.empty()) return 0;
  double s = 0;
  for (const auto* r : set) s += f(*r);
  return s / set.size();
}

// ---------------------------------------------------------------------------------------
// Issue 12: scanner degradations of the models with truth, and truth-free checks of the
// real scans. Peers at their example settings only (what a user would run).

struct ScanRun {
  std::string case_name, degradation, normals;
  std::size_t points = 0, outliers = 0;
  double spacing = 0;
  tools::Score ours, vcm, pca;
  double ours_seconds = 0, rotation_f1 = 0;
  std::size_t ours_vertices = 0, rotated_vertices = 0, ours_outliers_found = 0;
  bench::TruthFreeChecks checks;
  std::string error;
};

// Ours on the cloud and on its rigidly moved copy: the lines of the moved copy, moved
// back, against the first lines (F1 at tau).
double rotation_agreement(const std::vector<fl::Vec3>& points, const fl::Parameters& params,
                          const fl::LineMesh& lines, double tau, std::size_t* moved_vertices) {
  const bench::RigidMotion motion = bench::make_rigid_motion(points);
  std::vector<fl::Vec3> moved(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) moved[i] = motion.apply(points[i]);
  fl::Result r = fl::extract_feature_lines(moved, params);
  for (auto v : r.lines.vertices()) r.lines.set_point(v, motion.invert(r.lines.point(v)));
  *moved_vertices = r.lines.n_vertices();
  return std::min(bench::lines_agreement(r.lines, lines, tau),
                  bench::lines_agreement(lines, r.lines, tau));
}

// Ours on a copy of the cloud, `back` mapping its lines onto the cloud: F1 against `lines`,
// the smaller of the two directions.
double copy_agreement(const std::vector<fl::Vec3>& copy, const std::function<fl::Vec3(const fl::Vec3&)>& back,
                      const fl::Parameters& params, const fl::LineMesh& lines, double tau) {
  fl::Result r = fl::extract_feature_lines(copy, params);
  for (auto v : r.lines.vertices()) r.lines.set_point(v, back(r.lines.point(v)));
  return std::min(bench::lines_agreement(r.lines, lines, tau), bench::lines_agreement(lines, r.lines, tau));
}

// The two controls of the rotation F1 (issue 12): an exact motion, (x, y, z) -> (-z, x, -y),
// which keeps every bit and changes only the axes (the Morton order, the grid cells, the
// order of the sums): F1 1 unless a decision depends on the axes; and no motion, every
// coordinate moved by at most one unit in the last place (seeded): the float rounding a
// rotation brings, without any rotation.
double exact_motion_agreement(const std::vector<fl::Vec3>& points, const fl::Parameters& params,
                              const fl::LineMesh& lines, double tau) {
  std::vector<fl::Vec3> turned(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    turned[i] = fl::Vec3(-points[i][2], points[i][0], -points[i][1]);
  return copy_agreement(turned, [](const fl::Vec3& q) { return fl::Vec3(q[1], -q[2], -q[0]); },
                        params, lines, tau);
}

double one_ulp_agreement(const std::vector<fl::Vec3>& points, const fl::Parameters& params,
                         const fl::LineMesh& lines, double tau) {
  std::vector<fl::Vec3> jittered(points);
  std::uint64_t state = 0x2545F4914F6CDD1Dull;
  for (auto& p : jittered)
    for (int d = 0; d < 3; ++d) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const int step = int((state >> 33) % 3);  // 0, 1, 2: down, stay, up
      if (step != 1) p[d] = std::nextafter(p[d], step == 0 ? -INFINITY : INFINITY);
    }
  return copy_agreement(jittered, [](const fl::Vec3& q) { return q; }, params, lines, tau);
}

int run_degradations(const Options& o) {
  const auto t_start = Clock::now();
  std::vector<std::string> names = o.cases;
  if (names.empty()) names = {"cube", "stepped_block", "fandisk", "block", "chamfer_cube", "abc6"};
  std::vector<bench::Case> cases;
  VcmGrid vg;
  try {
    cases = bench::make_cases(names, o.data, o.size);
    if (o.vcm) vg = make_vcm_grid(o.data);
  } catch (const std::exception& e) {
    std::cerr << "featurelines_quality: " << e.what() << "\n";
    return 1;
  }
  PcaGrid pg;
  std::vector<ScanRun> runs;
  for (const auto& c : cases) {
    if (c.mesh.triangles.empty()) {
      std::cerr << "skipping " << c.name << ": a given cloud, no surface to degrade\n";
      continue;
    }
    for (auto d : o.degradation_classes) {
      const auto t0 = Clock::now();
      const std::uint64_t seed = 0x9E3779B97F4A7C15ull * (std::uint64_t(d) + 1) ^
                                 std::hash<std::string>()(c.name);
      const bench::DegradedCloud cloud = bench::degrade(c.mesh, c.truth, o.size, d, seed);
      ScanRun r;
      r.case_name = c.name;
      r.degradation = bench::degradation_name(d);
      r.points = cloud.points.size();
      r.outliers = cloud.outlier_count;
      r.spacing = cloud.spacing;
      const double tau = 2 * cloud.spacing;
      try {
        const auto t1 = Clock::now();
        const fl::Result res = fl::extract_feature_lines(cloud.points, o.params);
        r.ours_seconds = since(t1);
        r.ours = tools::score_lines(res.lines, cloud.truth, tau);
        r.ours_vertices = res.lines.n_vertices();
        r.ours_outliers_found = res.report.outlier_count;
        r.normals = std::string(res.report.normals) + " noise " + fixed(res.report.noise_level) + " spread " + fixed(res.report.spread_ratio) + " border pts " + std::to_string(res.report.border_point_count) + " dropped " + std::to_string(res.report.border_vertex_count);
        r.checks = bench::check_without_truth(cloud.points, res.lines);
        r.rotation_f1 = rotation_agreement(cloud.points, o.params, res.lines, tau, &r.rotated_vertices);
        if (!o.lines_dir.empty()) {
          std::filesystem::create_directories(o.lines_dir);
          const std::string stem = o.lines_dir + "/" + c.name + "_" + r.degradation;
          fl::write_lines_obj(stem + ".obj", res.lines);
          // The degraded cloud and its clipped truth beside the lines (scripts/render_lines.py).
          std::ofstream xyz(stem + ".xyz");
          for (const fl::Vec3& p : cloud.points) xyz << p[0] << " " << p[1] << " " << p[2] << "\n";
          std::ofstream truth(stem + "_truth.obj");
          for (const auto& s : cloud.truth)
            truth << "v " << s.a[0] << " " << s.a[1] << " " << s.a[2] << "\nv " << s.b[0] << " "
                  << s.b[1] << " " << s.b[2] << "\nl -2 -1\n";
        }
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      if (o.vcm) {
        double t = 0;
        const auto base = bench::vcm::offset(cloud.points, vg.example_a * cloud.spacing, t);
        const auto cov = bench::vcm::convolve(cloud.points, base, vg.example_b * cloud.spacing, t);
        const auto ratio = bench::vcm::edge_ratio(cov, t);
        r.vcm = tools::score_points(bench::points_above(cloud.points, ratio, vg.example_threshold, true), cloud.truth, tau);
      }
      if (o.pca) {
        double t = 0;
        const auto sigma = bench::surface_variation(cloud.points, pg.example_k, t);
        r.pca = tools::score_points(bench::points_above(cloud.points, sigma, pg.example_threshold, false), cloud.truth, tau);
      }
      std::cerr << c.name << " " << r.degradation << " N=" << r.points << ": ours F1 "
                << fixed(r.ours.f1) << " (P " << fixed(r.ours.precision) << " R " << fixed(r.ours.recall)
                << "), VCM " << fixed(r.vcm.f1) << ", PCA " << fixed(r.pca.f1) << ", rotation F1 "
                << fixed(r.rotation_f1) << ", bridges " << r.checks.bridges << ", outliers " << r.outliers << "/" << r.ours_outliers_found << " " << r.normals << " "
                << r.error << " [" << fixed(since(t0), 1) << " s]\n";
      runs.push_back(r);
    }
  }
  if (runs.empty()) return 1;

  std::ostringstream summary, per, csv;
  summary << "| degradation | clouds | ours F1 | ours P | ours R | VCM example F1 | PCA example F1 | ours bridges | rotation F1 (min) |\n"
             "|---|---|---|---|---|---|---|---|---|\n";
  double all_ours = 0, all_vcm = 0, all_pca = 0, min_class = 1;
  bool above_peers = true;
  for (auto d : o.degradation_classes) {
    const std::string name = bench::degradation_name(d);
    double f = 0, p = 0, rc = 0, v = 0, q = 0, rot = 1;
    std::size_t n = 0, bridges = 0;
    for (const auto& r : runs)
      if (r.degradation == name) {
        f += r.ours.f1; p += r.ours.precision; rc += r.ours.recall; v += r.vcm.f1; q += r.pca.f1;
        rot = std::min(rot, r.rotation_f1);
        bridges += r.checks.bridges;
        ++n;
      }
    if (n == 0) continue;
    summary << "| " << name << " | " << n << " | " << fixed(f / n) << " | " << fixed(p / n) << " | "
            << fixed(rc / n) << " | " << (o.vcm ? fixed(v / n) : "-") << " | " << (o.pca ? fixed(q / n) : "-")
            << " | " << bridges << " | " << fixed(rot) << " |\n";
    min_class = std::min(min_class, f / n);
    if ((o.vcm && f <= v) || (o.pca && f <= q)) above_peers = false;
  }
  for (const auto& r : runs) {
    all_ours += r.ours.f1;
    all_vcm += r.vcm.f1;
    all_pca += r.pca.f1;
  }
  const double m = all_ours / runs.size();
  summary << "| all | " << runs.size() << " | **" << fixed(m) << "** | | | "
          << (o.vcm ? fixed(all_vcm / runs.size()) : "-") << " | " << (o.pca ? fixed(all_pca / runs.size()) : "-")
          << " | | |\n";
  std::ostringstream targets;
  targets << "- mean F1 >= 0.92: " << fixed(m) << (m >= 0.92 ? " PASS" : " FAIL") << "\n"
          << "- every class >= 0.88: worst " << fixed(min_class) << (min_class >= 0.88 ? " PASS" : " FAIL") << "\n"
          << "- every class above both peers: " << (above_peers ? "PASS" : "FAIL") << "\n";
  csv << "case,degradation,points,outliers,spacing,ours_p,ours_r,ours_f1,vcm_f1,pca_f1,ours_vertices,"
         "open_ends,bridges,border_length,rotation_f1,rotated_vertices,seconds,error\n";
  per << "| case | degradation | points | ours P | ours R | ours F1 | VCM F1 | PCA F1 | vertices | open ends | bridges | rotation F1 | time (s) |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    per << "| " << r.case_name << " | " << r.degradation << " | " << r.points << " | " << fixed(r.ours.precision)
        << " | " << fixed(r.ours.recall) << " | " << fixed(r.ours.f1) << " | " << fixed(r.vcm.f1) << " | "
        << fixed(r.pca.f1) << " | " << r.ours_vertices << " | " << r.checks.open_ends << " | "
        << r.checks.bridges << " | " << fixed(r.rotation_f1) << " | " << fixed(r.ours_seconds, 2) << " |\n";
    csv << r.case_name << "," << r.degradation << "," << r.points << "," << r.outliers << "," << r.spacing << ","
        << r.ours.precision << "," << r.ours.recall << "," << r.ours.f1 << "," << r.vcm.f1 << "," << r.pca.f1 << ","
        << r.ours_vertices << "," << r.checks.open_ends << "," << r.checks.bridges << "," << r.checks.border_length
        << "," << r.rotation_f1 << "," << r.rotated_vertices << "," << r.ours_seconds << ",\"" << r.error << "\"\n";
  }
  std::ostringstream md;
  md << "# Scanner degradations (issue 12)\n\nWritten by `bench/run_quality.sh --degradations --out "
        "bench/results` (bench/degrade.cpp). " << runs.size() << " clouds, " << std::fixed
     << std::setprecision(0) << since(t_start) << " s.\n\n" << std::defaultfloat
     << "- Each mesh is oversampled uniformly by area (seeded) and thinned as a scanner would "
        "sample it, to about " << o.size << " points: **density8:1** (density falling 8:1 "
        "along an oblique direction), **holes** (6 balls of radius 6% of the diagonal removed), "
        "**stripes** (slabs 0.25 spacings wide every 2.5 spacings along an oblique direction: "
        "dense lines with gaps of 2.25 spacings), **outliers1%** (1% of the points uniform in "
        "the bounding box), **mix+noise** (all four, and Gaussian noise of 0.1% of the diagonal).\n"
     << "- Truth: the mesh's, clipped to where a surface point lies within 3 spacings (the holes "
        "take their creases with them). tau = 2 spacings, spacing = sqrt(area / surface points).\n"
     << "- Ours: " << describe(o.params) << (o.param_changes.empty() ? " (the defaults)" : " (changed)")
     << ". VCM: CGAL's edges_example setting (R = " << fixed(vg.example_a, 2) << " s, r = "
     << fixed(vg.example_b, 2) << " s, threshold 0.16). PCA: k = 16, sigma > 0.05.\n"
     << "- Bridges: line edges longer than 4 local spacings or passing farther than 2 local "
        "spacings from every point. Rotation F1: our lines on a rotated (37 degrees about "
        "(1,2,3)) and translated (3 diagonals) copy, moved back, against our lines on the "
        "cloud, the smaller of the two directions, tau = 2 spacings.\n\n"
     << "## Summary: mean F1 per degradation\n\n" << summary.str() << "\n## Targets\n\n"
     << targets.str() << "\n## Per cloud\n\n" << per.str();
  std::cout << summary.str() << "\n" << targets.str();
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    std::ofstream(o.out + "/degradations.md") << md.str();
    std::ofstream(o.out + "/degradations.csv") << csv.str();
    std::cerr << "wrote " << o.out << "/degradations.md, degradations.csv\n";
  }
  return 0;
}

int run_real_scans(const Options& o) {
  const char* files[] = {"kinect_boxes_mosd_test5.ply", "laser_facade_pcl.ply"};
  std::ostringstream table;
  table << "| scan | points | line vertices | edges | open ends | bridges | longest edge (local spacings) "
           "| line length (spacings) | within 2 spacings of the border | rotation F1 | vertices rotated "
           "| F1, axes permuted (exact) | F1, 1-ulp jitter | time (s) |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const char* f : files) {
    try {
      const fl::PointCloud cloud = fl::read_point_cloud(o.data + "/" + f);
      const auto t0 = Clock::now();
      const fl::Result res = fl::extract_feature_lines(cloud.points, o.params);
      const double seconds = since(t0);
      const bench::TruthFreeChecks c = bench::check_without_truth(cloud.points, res.lines);
      std::size_t moved = 0;
      const double rot = rotation_agreement(cloud.points, o.params, res.lines, 2 * c.median_spacing, &moved);
      const double exact = exact_motion_agreement(cloud.points, o.params, res.lines, 2 * c.median_spacing);
      const double ulp = one_ulp_agreement(cloud.points, o.params, res.lines, 2 * c.median_spacing);
      if (!o.lines_dir.empty()) {
        std::filesystem::create_directories(o.lines_dir);
        fl::write_lines_obj(o.lines_dir + "/" + std::string(f).substr(0, std::string(f).size() - 4) + ".obj", res.lines);
      }
      table << "| " << f << " | " << cloud.points.size() << " | " << c.line_vertices << " | " << c.line_edges
            << " | " << c.open_ends << " | " << c.bridges << " | " << fixed(c.longest_edge_spacings, 1) << " | "
            << fixed(c.line_length, 0) << " | " << fixed(c.border_length, 0) << " (" 
            << fixed(c.line_length > 0 ? 100 * c.border_length / c.line_length : 0, 1) << "%) | " << fixed(rot)
            << " | " << moved << " | " << fixed(exact) << " | " << fixed(ulp) << " | " << fixed(seconds, 2) << " |\n";
      std::cerr << f << ": " << fl::format_table1(res.report) << " spread " << res.report.spread_ratio << "\n";
    } catch (const std::exception& e) {
      std::cerr << "featurelines_quality: " << f << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::ostringstream md;
  md << "# Real scans, truth-free checks (issue 12)\n\nWritten by `bench/run_quality.sh --real-scans "
        "--out bench/results`. Ours: " << describe(o.params)
     << (o.param_changes.empty() ? " (the defaults)" : " (changed)") << ".\n\n"
     << "Local spacing: r_8 sqrt(pi / 8), r_8 the distance to the 8th nearest neighbour. Bridge: "
        "an edge longer than 4 local spacings or passing farther than 2 local spacings from every "
        "point. Border points: the 16 nearest neighbours, projected into their plane, leave an "
        "angular gap over 100 degrees. Rotation F1: as in degradations.md, tau = 2 median "
        "spacings. Its two controls, same tau: axes permuted (the cloud turned by (x, y, z) -> "
        "(-z, x, -y), exact in float: only the axes change) and 1-ulp jitter (no motion, every "
        "coordinate moved to a neighbouring float or kept, seeded: the rounding a rotation "
        "brings). Lengths in median local spacings.\n\n" << table.str();
  std::cout << table.str();
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    std::ofstream(o.out + "/real_scans.md") << md.str();
    std::cerr << "wrote " << o.out << "/real_scans.md\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "featurelines_quality: " << e.what() << "\n" << kUsage;
    return 2;
  }
  if (o.vcm && !bench::vcm::available()) {
    std::cerr << "featurelines_quality: built without CGAL (libcgal-dev not found): the VCM "
                 "peer is skipped\n";
    o.vcm = false;
  }
  if (o.degradations) return run_degradations(o);
  if (o.real_scans) return run_real_scans(o);
  const auto t_start = Clock::now();

  std::vector<bench::Case> cases;
  VcmGrid vg;
  PcaGrid pg;
  try {
    cases = bench::make_cases(o.cases, o.data, o.size);
    if (o.vcm) vg = make_vcm_grid(o.data);
  } catch (const std::exception& e) {
    std::cerr << "featurelines_quality: " << e.what() << "\n";
    return 1;
  }

  // The clouds, in order: each case at each noise level, then the extra sizes.
  struct Job {
    std::size_t case_index, size;
    double noise;
    bool main_suite;
  };
  std::vector<Job> jobs;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    for (std::size_t n : cases[ci].sizes)
      for (double noise : o.noise) jobs.push_back({ci, n, noise, true});
    if (o.extra_sizes && std::find(o.noise.begin(), o.noise.end(), 0.0) != o.noise.end())
      for (std::size_t n : cases[ci].clean_only_sizes) jobs.push_back({ci, n, 0.0, false});
  }

  std::vector<CloudResult> results;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const Job& job = jobs[j];
    const bench::Case& c = cases[job.case_index];
    const auto t0 = Clock::now();
    const bench::Cloud cloud = bench::make_cloud(c, job.case_index, job.size, job.noise, job.main_suite);
    results.push_back(run_cloud(c, cloud, o, vg, pg));
    const CloudResult& r = results.back();
    std::cerr << "[" << j + 1 << "/" << jobs.size() << "] " << c.name << " N=" << cloud.size
              << " noise=" << pct(job.noise) << ": ours F1 "
              << (r.ours.failed ? std::string("FAILED (") + r.ours.error + ")" : fixed(r.ours.score.f1))
              << " (" << fixed(r.ours.seconds, 2) << " s)";
    if (!r.vcm.empty()) std::cerr << ", VCM oracle " << fixed(r.vcm[oracle(r.vcm)].score.f1);
    if (!r.pca.empty()) std::cerr << ", PCA oracle " << fixed(r.pca[oracle(r.pca)].score.f1);
    std::cerr << "  [" << fixed(since(t0), 1) << " s]\n";
  }
  if (results.empty()) {
    std::cerr << "featurelines_quality: nothing to run\n";
    return 1;
  }

  // Peers' best single settings over all clouds of this run.
  const std::vector<std::string> sets{"prismatic", "curved", "smooth"};
  std::map<std::string, std::size_t> vcm_single_of, pca_single_of;
  for (const auto& set : sets) {
    vcm_single_of[set] = o.vcm ? best_single(results, true, set) : 0;
    pca_single_of[set] = o.pca ? best_single(results, false, set) : 0;
  }
  const std::size_t vcm_single = vcm_single_of["prismatic"];
  const std::size_t pca_single = pca_single_of["prismatic"];
  const std::size_t vcm_example = o.vcm ? vg.example_index() : 0;
  const std::size_t pca_example = o.pca ? pg.example_index() : 0;

  const auto rows_of = [&](const CloudResult& r) {
    std::vector<Row> rows;
    rows.push_back({"ours", "defaults" + std::string(o.param_changes.empty() ? "" : " + changes"), r.ours, true});
    if (o.vcm) {
      rows.push_back({"VCM example", vg.setting(vcm_example), r.vcm[vcm_example], false});
      const std::size_t single = vcm_single_of.at(r.set);
      rows.push_back({"VCM best single", vg.setting(single), r.vcm[single], false});
      const std::size_t b = oracle(r.vcm);
      rows.push_back({"VCM oracle", vg.setting(b), r.vcm[b], false});
    }
    if (o.pca) {
      rows.push_back({"PCA example", pg.setting(pca_example), r.pca[pca_example], false});
      const std::size_t single = pca_single_of.at(r.set);
      rows.push_back({"PCA best single", pg.setting(single), r.pca[single], false});
      const std::size_t b = oracle(r.pca);
      rows.push_back({"PCA oracle", pg.setting(b), r.pca[b], false});
    }
    return rows;
  };

  // The summary: per noise level, over the main suite (the 5k/100k variants apart).
  std::vector<std::string> methods;
  for (const auto& row : rows_of(results.front())) methods.push_back(row.method);
  std::vector<double> levels = o.noise;
  std::ostringstream summary, times;
  {
    summary << "| noise | clouds |";
    for (const auto& m : methods) summary << " " << m << " |";
    summary << "\n|---|---|";
    for (std::size_t i = 0; i < methods.size(); ++i) summary << "---|";
    summary << "\n";
    times << summary.str();
    const auto line = [&](const std::string& label, const std::vector<const CloudResult*>& set) {
      if (set.empty()) return;
      summary << "| " << label << " | " << set.size() << " |";
      times << "| " << label << " | " << set.size() << " |";
      for (std::size_t m = 0; m < methods.size(); ++m) {
        summary << " " << fixed(mean_of(set, [&](const CloudResult& r) { return rows_of(r)[m].run.score.f1; })) << " |";
        times << " " << fixed(mean_of(set, [&](const CloudResult& r) { return rows_of(r)[m].run.seconds; }), 2) << " |";
      }
      summary << "\n";
      times << "\n";
    };
    const std::string header = summary.str();
    summary.str("");
    times.str("");
    for (const std::string& name : {std::string("prismatic"), std::string("curved")}) {
      bool any = false;
      for (const auto& r : results) any = any || r.set == name;
      if (!any) continue;
      if (name != "prismatic") {
        summary << "\n**" << name << " set**\n\n";
        times << "\n**" << name << " set**\n\n";
      }
      summary << header;
      times << header;
      std::vector<const CloudResult*> all;
      for (double level : levels) {
        std::vector<const CloudResult*> set;
        for (const auto& r : results)
          if (r.main_suite && r.noise == level && r.set == name) set.push_back(&r);
        line(pct(level), set);
        all.insert(all.end(), set.begin(), set.end());
      }
      if (levels.size() > 1) line("all", all);
    }
  }
  // The smooth controls: our total line length over the bounding-box diagonal.
  std::ostringstream smooth;
  {
    std::vector<std::string> names;
    for (const auto& r : results)
      if (r.set == "smooth" && std::find(names.begin(), names.end(), cases[r.case_index].name) == names.end())
        names.push_back(cases[r.case_index].name);
    if (!names.empty()) {
      smooth << "| case |";
      for (double level : levels) smooth << " " << pct(level) << " |";
      smooth << "\n|---|";
      for (std::size_t i = 0; i < levels.size(); ++i) smooth << "---|";
      smooth << "\n";
      for (const auto& n : names) {
        smooth << "| " << n << " |";
        for (double level : levels)
          for (const auto& r : results)
            if (cases[r.case_index].name == n && r.noise == level && r.main_suite)
              smooth << " " << fixed(r.length_per_diagonal) << " |";
        smooth << "\n";
      }
    }
  }

  // Targets for ours (issue 4), measured.
  std::ostringstream targets;
  std::ostringstream machine;
  {
    std::vector<const CloudResult*> clean, mid, all;
    for (const auto& r : results) {
      if (!r.main_suite || r.set != "prismatic") continue;
      all.push_back(&r);
      if (r.noise == 0) clean.push_back(&r);
      if (std::abs(r.noise - 0.002) < 1e-12) mid.push_back(&r);
    }
    const auto f1 = [](const CloudResult& r) { return r.ours.score.f1; };
    const auto verdict = [](bool ok) { return ok ? "PASS" : "FAIL"; };
    if (!clean.empty()) {
      const double m = mean_of(clean, f1);
      targets << "- clean clouds, mean F1 >= 0.95: " << fixed(m) << " " << verdict(m >= 0.95) << "\n";
      const CloudResult* worst = *std::min_element(clean.begin(), clean.end(), [](auto* a, auto* b) { return a->ours.score.f1 < b->ours.score.f1; });
      targets << "- clean clouds, every case F1 >= 0.85: worst " << cases[worst->case_index].name << " "
              << fixed(worst->ours.score.f1) << " " << verdict(worst->ours.score.f1 >= 0.85) << "\n";
      machine << " clean_mean_f1=" << fixed(m) << " clean_min_f1=" << fixed(worst->ours.score.f1);
    }
    if (!mid.empty()) {
      const double m = mean_of(mid, f1);
      targets << "- 0.2% noise, mean F1 >= 0.90: " << fixed(m) << " " << verdict(m >= 0.90) << "\n";
      machine << " noise02_mean_f1=" << fixed(m);
    }
    if (!all.empty()) {
      const double m = mean_of(all, f1);
      machine << " overall_mean_f1=" << fixed(m);
      targets << "- overall mean F1 above the peers' best single setting: ours " << fixed(m);
      bool ok = true;
      if (o.vcm) {
        const double v = mean_of(all, [&](const CloudResult& r) { return r.vcm[vcm_single].score.f1; });
        targets << ", VCM " << fixed(v);
        ok = ok && m > v;
        machine << " vcm_single_mean_f1=" << fixed(v);
      }
      if (o.pca) {
        const double v = mean_of(all, [&](const CloudResult& r) { return r.pca[pca_single].score.f1; });
        targets << ", PCA " << fixed(v);
        ok = ok && m > v;
        machine << " pca_single_mean_f1=" << fixed(v);
      }
      targets << " " << (o.vcm || o.pca ? verdict(ok) : "n/a (no peer run)") << "\n";
    }
    // Issue 11: the curved set and the smooth controls.
    std::vector<const CloudResult*> curved_clean, curved_mid;
    double smooth_worst = -1;
    std::string smooth_worst_name;
    for (const auto& r : results) {
      if (!r.main_suite) continue;
      if (r.set == "curved" && r.noise == 0) curved_clean.push_back(&r);
      if (r.set == "curved" && std::abs(r.noise - 0.002) < 1e-12) curved_mid.push_back(&r);
      if (r.set == "smooth" && r.length_per_diagonal > smooth_worst) {
        smooth_worst = r.length_per_diagonal;
        smooth_worst_name = cases[r.case_index].name + " at " + pct(r.noise);
      }
    }
    if (!curved_clean.empty()) {
      const double m = mean_of(curved_clean, f1);
      targets << "- curved set, clean, mean F1 >= 0.85: " << fixed(m) << " " << verdict(m >= 0.85) << "\n";
      machine << " curved_clean_mean_f1=" << fixed(m);
    }
    if (!curved_mid.empty()) {
      const double m = mean_of(curved_mid, f1);
      targets << "- curved set, 0.2% noise, mean F1 >= 0.80: " << fixed(m) << " " << verdict(m >= 0.80) << "\n";
      machine << " curved_noise02_mean_f1=" << fixed(m);
    }
    if (smooth_worst >= 0) {
      targets << "- smooth controls, every one <= 0.05 of its diagonal in lines: worst "
              << smooth_worst_name << " " << fixed(smooth_worst) << " " << verdict(smooth_worst <= 0.05) << "\n";
      machine << " smooth_max_length=" << fixed(smooth_worst);
    }
    // Closed loops on the clean cube, stepped block and fandisk.
    for (const auto* r : clean) {
      const std::string& n = cases[r->case_index].name;
      if (r->set != "prismatic") continue;
      const bool wanted = n == "cube" || n.find("step") != std::string::npos || n == "fandisk";
      if (!wanted) continue;
      targets << "- clean " << n << ", every true closed loop closed: " << r->ours.loops_closed
              << " of " << r->loops_total << " " << verdict(r->ours.loops_closed == r->loops_total && !r->ours.failed) << "\n";
      machine << " loops_" << n << "=" << r->ours.loops_closed << "/" << r->loops_total;
    }
  }

  // Per-cloud tables.
  std::ostringstream per_case, csv, grid_csv;
  csv << "label,case,points,noise_percent,spacing,tau,method,setting,precision,recall,f1,output,"
         "open_ends,junctions,components,loops_closed,loops_total,seconds,error,set,"
         "line_length_per_diagonal\n";
  grid_csv << "label,case,points,noise_percent,peer,setting,precision,recall,f1,output,seconds\n";
  for (const auto& r : results) {
    const bench::Case& c = cases[r.case_index];
    per_case << "### " << c.name << ", " << r.size << " points, noise " << pct(r.noise)
             << "\n\ntau = " << std::setprecision(4) << r.tau << " (spacing " << r.spacing << ")";
    if (!r.point_truth) per_case << ", " << r.loops_total << " true closed loops";
    per_case << "; ours: " << r.ours_vertices << " line vertices, " << r.ours_edges
             << " edges, total length " << fixed(r.length_per_diagonal) << " x the diagonal\n\n";
    per_case << "| method | setting | P | R | F1 | output | open ends | junctions | components | closed loops | time (s) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& row : rows_of(r)) {
      const auto& s = row.run.score;
      per_case << "| " << row.method << " | " << row.setting << " | ";
      if (row.run.failed) {
        per_case << "failed: " << row.run.error << " | | | | | | | | |\n";
      } else {
        per_case << fixed(s.precision) << " | " << fixed(s.recall) << " | " << fixed(s.f1) << " | "
                 << row.run.output << " | ";
        if (row.lines) {
          per_case << s.open_ends << " | " << s.junctions << " | " << s.components << " | ";
          if (r.point_truth) per_case << "- | ";
          else per_case << row.run.loops_closed << "/" << r.loops_total << " | ";
        } else {
          per_case << "- | - | - | - | ";
        }
        per_case << fixed(row.run.seconds, 2) << " |\n";
      }
      csv << o.label << "," << c.name << "," << r.size << "," << r.noise * 100 << "," << r.spacing << ","
          << r.tau << "," << row.method << "," << row.setting << "," << s.precision << "," << s.recall
          << "," << s.f1 << "," << row.run.output << "," << (row.lines ? std::to_string(s.open_ends) : "") << ","
          << (row.lines ? std::to_string(s.junctions) : "") << ","
          << (row.lines ? std::to_string(s.components) : "") << ","
          << (row.lines && !r.point_truth ? std::to_string(row.run.loops_closed) : "") << ","
          << (row.lines && !r.point_truth ? std::to_string(r.loops_total) : "") << ","
          << row.run.seconds << ",\"" << row.run.error << "\"," << r.set << ","
          << (row.lines ? std::to_string(r.length_per_diagonal) : "") << "\n";
    }
    per_case << "\n";
    for (std::size_t s = 0; s < r.vcm.size(); ++s)
      grid_csv << o.label << "," << c.name << "," << r.size << "," << r.noise * 100 << ",VCM," << vg.setting(s) << ","
               << r.vcm[s].score.precision << "," << r.vcm[s].score.recall << "," << r.vcm[s].score.f1 << ","
               << r.vcm[s].output << "," << r.vcm[s].seconds << "\n";
    for (std::size_t s = 0; s < r.pca.size(); ++s)
      grid_csv << o.label << "," << c.name << "," << r.size << "," << r.noise * 100 << ",PCA," << pg.setting(s) << ","
               << r.pca[s].score.precision << "," << r.pca[s].score.recall << "," << r.pca[s].score.f1 << ","
               << r.pca[s].output << "," << r.pca[s].seconds << "\n";
  }

  // Sample sizes: the cases run at several sizes, clean.
  std::ostringstream sizes;
  {
    std::map<std::size_t, std::vector<const CloudResult*>> by_case;
    for (const auto& r : results)
      if (r.noise == 0) by_case[r.case_index].push_back(&r);
    for (auto& [ci, set] : by_case) {
      if (set.size() < 2) continue;
      std::sort(set.begin(), set.end(), [](auto* a, auto* b) { return a->size < b->size; });
      sizes << "\n" << cases[ci].name << ", clean:\n\n| points | method | F1 | time (s) |\n|---|---|---|---|\n";
      for (const auto* r : set)
        for (const Row& row : rows_of(*r))
          sizes << "| " << r->size << " | " << row.method << " | " << fixed(row.run.score.f1) << " | "
                << fixed(row.run.seconds, 2) << " |\n";
    }
  }

  std::size_t mismatches = 0;
  for (const auto& r : results) mismatches += r.vcm_check_mismatches;

  std::ostringstream md;
  md << "# Quality benchmark\n\n"
     << "Written by `bench/quality.cpp` (reproduce: `bench/run_quality.sh`). "
     << results.size() << " clouds, " << std::fixed << std::setprecision(0) << since(t_start)
     << " s on " << std::thread::hardware_concurrency() << " hardware threads.\n\n";
  md << std::defaultfloat << std::setprecision(6);
  md << "## How\n\n"
     << "- Each mesh is sampled uniformly by area (seeded) at " << o.size
     << " points (fandisk also at 5k and 100k, clean), with Gaussian noise of standard "
        "deviation 0, 0.1, 0.2, 0.5% of the bounding-box diagonal; mesh vertices are never "
        "the cloud. The two given clouds are used as they are (plus the same noise).\n"
     << "- Scoring (tools/evaluation.h, the same for every method): tau = 2 x spacing, "
        "spacing = sqrt(area / N). Lines are sampled every tau/10. P = share of the output "
        "within tau of a true edge, R = share of the true edge length with output within "
        "tau, F1. Peers output flagged points, scored the same way (score_points).\n"
     << "- pcednet0134: the truth is labelled points: R = share of labelled points with "
        "output within tau, P = share of output within tau of a labelled point "
        "(bench/scoring.cpp); its spacing comes from an area estimated from the points.\n"
     << "- Closed loops: the true closed loops are the boundary loops of the patches the "
        "truth cuts the mesh into (bench/cases.cpp, closed_loops_of_patches); a loop counts "
        "when tools::closed_loops_recovered finds the output closed along it.\n"
     << "- Ours: " << describe(o.params)
     << (o.param_changes.empty() ? " (the defaults)" : " (changed from the defaults)") << ".\n";
  if (o.vcm)
    md << "- VCM (CGAL " << "5.5, compute_vcm + vcm_is_on_feature_edge): offset R = a x spacing, "
          "convolution r = b x spacing. Example = CGAL's edges_example.cpp (R = 0.2, r = 0.1, "
          "threshold 0.16 on data/fandisk.off, i.e. a = " << fixed(vg.example_a, 2) << ", b = "
       << fixed(vg.example_b, 2) << " spacings of that 6475-point cloud). Grid: a in {"
       << list(vg.a) << "}, b in {" << list(vg.b) << "}, thresholds {" << list(vg.thresholds)
       << "}. Best single: "
       << vg.setting(vcm_single) << (vg.on_border(vcm_single) ? " (on the border of the grid)" : "")
       << " (prismatic set; curved set: " << vg.setting(vcm_single_of["curved"]) << "). Check: the threshold sweep flagged " << mismatches
       << " points differently from vcm_is_on_feature_edge.\n";
  if (o.pca)
    md << "- PCA surface variation (Pauly et al. 2003): sigma = l0/(l0+l1+l2) over the k "
          "nearest neighbours, flagged if sigma > t. Example (our reading; the paper is "
          "multi-scale and gives no single-scale default): k = 16, t = 0.05. Grid: k in {"
       << list(std::vector<double>(pg.k.begin(), pg.k.end()), 0) << "}, thresholds {"
       << list(pg.thresholds) << "}. Best single: "
       << pg.setting(pca_single) << (pg.on_border(pca_single) ? " (on the border of the grid)" : "")
       << " (prismatic set; curved set: " << pg.setting(pca_single_of["curved"]) << ").\n";
  md << "- Sets (issue 11): *prismatic* (the original suite: the first table), *curved* "
        "(creases between curved patches; fillet rims are not creases: the project's filleted "
        "box, bent tube with four rims and ridged sphere, and six ABC models with their "
        "`sharp: true` curves as truth) and *smooth* controls (torus, sphere, bent capsule, "
        "ellipsoid, freeform bump: no crease, scored by our total line length / diagonal). "
        "Each set's means, and the peers' best single setting, are its own.\n";
  md << "- Best single = the setting with the best mean F1 over all clouds of this run's set; "
        "oracle = the best setting per cloud (no user has it). \"output\" = line vertices (ours) or "
        "flagged points (peers): a band of flagged points as wide as tau costs a peer no "
        "precision, so compare it with the truth length / spacing. Times: wall seconds per cloud; "
        "the peers run single-threaded, ours with `threads` as above; a peer's time is that "
        "of the one setting (the grid search is not counted).\n\n";
  md << "## Summary: mean F1\n\n" << summary.str() << "\n## Summary: mean time per cloud (s)\n\n"
     << times.str() << "\n";
  if (!smooth.str().empty())
    md << "## Smooth controls: our total line length / bounding-box diagonal\n\n" << smooth.str() << "\n";
  md << "## Targets (ours)\n\n" << targets.str() << "\n";
  if (!sizes.str().empty()) md << "## Sample size\n" << sizes.str() << "\n";
  md << "## Cases\n\n";
  for (const auto& c : cases) {
    md << "- **" << c.name << "**: " << c.description << "; " << c.truth.size() << " truth segments";
    if (!c.truth_points.empty()) md << ", " << c.truth_points.size() << " truth points";
    md << ", " << c.closed_loops.size() << " closed loops";
    if (!c.notes.empty()) md << "; " << c.notes;
    const std::string check = truth_self_check(c, c.sizes.front());
    if (!check.empty()) md << "; " << check;
    md << ".\n";
  }
  md << "\n## Per cloud\n\n" << per_case.str();

  std::cout << "Mean F1\n" << summary.str() << "\nMean time (s)\n" << times.str()
            << "\nSmooth controls (line length / diagonal)\n" << smooth.str() << "\nTargets\n"
            << targets.str() << "\nSUMMARY" << machine.str() << "\n";
  if (!o.out.empty()) {
    const auto write = [&](const std::string& name, const std::string& text) {
      std::ofstream f(o.out + "/" + name);
      if (!f) throw std::runtime_error("cannot write " + o.out + "/" + name);
      f << text;
    };
    try {
      std::filesystem::create_directories(o.out);
      write("quality.md", md.str());
      write("quality.csv", csv.str());
      // Without a peer the grid would be its header alone: the one of an earlier run stays
      // (the peers do not depend on our code).
      if (o.vcm || o.pca) write("quality_grid.csv", grid_csv.str());
    } catch (const std::exception& e) {
      std::cerr << "featurelines_quality: " << e.what() << "\n";
      return 1;
    }
    std::cerr << "wrote " << o.out << "/quality.md, quality.csv"
              << (o.vcm || o.pca ? ", quality_grid.csv" : "") << "\n";
  }
  return 0;
}
