// The speed and scale benchmark (issue 5).
//
// For each size N: fandisk sampled with tools::sample_surface (seeded), written as binary
// PLY into a scratch folder, then the command-line program is run on it as a child process
// (--threads T --report -o lines.obj): wall time of the whole command, its peak resident
// memory (wait4's ru_maxrss) and the library's per-step times from its report. At one size
// (100k by default) our whole pipeline and CGAL::compute_vcm run side by side on the same
// cloud in this process, with the radii of CGAL's edges example scaled to the spacing as
// in the quality benchmark. Writes a Markdown table.
#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/parameter_table.h"
#include "featurelines/pipeline.h"
#include "featurelines/tools/sampling.h"

#ifdef FEATURELINES_SPEED_WITH_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/vcm_estimate_edges.h>
#endif

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using featurelines::Vec3;
using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<std::size_t> sizes{10000, 100000, 1000000, 4000000};
  // --params: changes from the defaults, for the in-process runs and as the program's flags.
  featurelines::Parameters parameters;
  std::vector<std::string> cli_flags;
  std::string cli;
  std::string scratch;
  std::string out;
  std::size_t vcm_size = 100000;
  std::size_t memory_size = 10000000;  // one run for the peak memory (0: none)
  int threads = 2;
  int repeats = 3;  // the CLI runs per size; the table keeps the fastest wall time
};

const char* const kUsage =
    "usage: featurelines_speed --cli PATH --scratch DIR [--out FILE.md] [--sizes N,N,...]\n"
    "                          [--threads T] [--repeats R] [--vcm-size N (0: none)]\n"
    "                          [--memory-size N (0: none)] [--params \"k=20,polish=0,...\"]\n"
    "--params: parameters of the library's table (the program's flags without \"--\"),\n"
    "comma-separated, for every run.\n";

std::vector<std::size_t> parse_sizes(const std::string& text) {
  std::vector<std::size_t> sizes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) sizes.push_back(std::stoull(item));
  return sizes;
}

struct Run {
  double wall = 0;
  long max_rss_kib = 0;
  std::string stdout_text;
  int status = -1;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs argv as a child, stdout into `log`; wall clock and the child's peak RSS.
Run run_child(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Run r;
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      close(fd);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  r.max_rss_kib = usage.ru_maxrss;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.stdout_text = read_text(log);
  return r;
}

/// The numbers of the "Time" row of Table 2: 9 values (the grow step is "a + b").
std::vector<double> step_times(const std::string& report) {
  std::vector<double> v;
  const std::size_t at = report.find("\nTime");
  if (at == std::string::npos) return v;
  std::istringstream row(report.substr(at + 5, report.find('\n', at + 1) - at - 5));
  std::string word;
  while (row >> word)
    if (word != "+") v.push_back(std::stod(word));
  return v;
}

/// The 1-minute load average (other processes competing for the cores).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one.empty() ? std::string("?") : one;
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string with_commas(std::size_t n) {
  std::string s = std::to_string(n), out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

#ifdef FEATURELINES_SPEED_WITH_CGAL
double time_compute_vcm(const std::vector<Vec3>& points, double offset_radius,
                        double convolution_radius) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto t0 = Clock::now();
  std::vector<Kernel::Point_3> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::array<double, 6>> cov;
  CGAL::compute_vcm(pts, cov, offset_radius, convolution_radius);
  std::size_t edges = 0;
  for (auto& c : cov) edges += CGAL::vcm_is_on_feature_edge(c, 0.16) ? 1 : 0;
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("  compute_vcm: %zu covariances, %zu on edges (threshold 0.16)\n", cov.size(), edges);
  return s;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n%s", a.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--cli") o.cli = value();
    else if (a == "--scratch") o.scratch = value();
    else if (a == "--out") o.out = value();
    else if (a == "--sizes") o.sizes = parse_sizes(value());
    else if (a == "--threads") o.threads = std::stoi(value());
    else if (a == "--repeats") o.repeats = std::max(1, std::stoi(value()));
    else if (a == "--vcm-size") o.vcm_size = std::stoull(value());
    else if (a == "--memory-size") o.memory_size = std::stoull(value());
    else if (a == "--params") {
      std::stringstream list(value());
      for (std::string kv; std::getline(list, kv, ',');) {
        const auto eq = kv.find('=');
        const featurelines::ParameterDescriptor* d =
            featurelines::find_parameter(kv.substr(0, eq));
        try {
          if (eq == std::string::npos || d == nullptr)
            throw featurelines::InvalidInput("--params: unknown or valueless '" + kv + "'");
          const double v = featurelines::parse_parameter_value(*d, kv.substr(eq + 1), kv.substr(0, eq));
          d->set(o.parameters, v);
          o.cli_flags.push_back("--" + std::string(d->flag) + "=" + featurelines::format_parameter_value(*d, v));
        } catch (const featurelines::InvalidInput& e) {
          std::fprintf(stderr, "%s\n%s", e.what(), kUsage);
          return 2;
        }
      }
    } else {
      std::fprintf(stderr, "unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (o.cli.empty() || o.scratch.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  mkdir(o.scratch.c_str(), 0755);

  const std::string data_dir = FEATURELINES_DATA_DIR;
  const featurelines::tools::TriangleMesh fandisk =
      featurelines::tools::read_triangle_mesh(data_dir + "/fandisk_pmp.off");
  [[maybe_unused]] const double area = featurelines::tools::surface_area(fandisk);

  // The executable's own footprint (libraries mapped, nothing read): subtracted from the
  // peak to give the bytes per point.
  long base_rss_kib = 0;
  {
    const Run help = run_child({o.cli, "--help"}, o.scratch + "/help.txt");
    base_rss_kib = help.max_rss_kib;
  }

  const std::string load_before = load_average();
  struct Row {
    std::size_t n;
    Run best;
    std::vector<double> steps;
    std::string summary;
  };
  std::vector<Row> rows;
  // The cloud of n points, sampled once and kept in the scratch directory.
  const auto sampled_cloud = [&](std::size_t n) {
    const std::string ply = o.scratch + "/fandisk_" + std::to_string(n) + ".ply";
    if (!file_exists(ply)) {
      std::printf("sampling %zu points -> %s\n", n, ply.c_str());
      std::fflush(stdout);
      const auto pts = featurelines::tools::sample_surface(fandisk, n, /*seed=*/n);
      featurelines::write_point_cloud_ply(ply, pts);
    }
    return ply;
  };
  for (std::size_t n : o.sizes) {
    const std::string ply = sampled_cloud(n);
    Row row{n, {}, {}, {}};
    row.best.wall = 1e300;
    for (int rep = 0; rep < o.repeats; ++rep) {
      const std::string obj = o.scratch + "/lines_" + std::to_string(n) + ".obj";
      std::vector<std::string> args{o.cli, ply, "-o", obj, "--report", "--threads",
                                    std::to_string(o.threads)};
      args.insert(args.end(), o.cli_flags.begin(), o.cli_flags.end());
      const Run r = run_child(args,
                              o.scratch + "/report_" + std::to_string(n) + ".txt");
      if (r.status != 0) {
        std::fprintf(stderr, "the CLI failed on %s (status %d)\n", ply.c_str(), r.status);
        return 1;
      }
      std::printf("N = %zu run %d: %.3f s, peak RSS %.1f MiB\n", n, rep + 1, r.wall,
                  r.max_rss_kib / 1024.0);
      std::fflush(stdout);
      if (r.wall < row.best.wall) row.best = r;
    }
    row.steps = step_times(row.best.stdout_text);
    row.summary = row.best.stdout_text.substr(0, row.best.stdout_text.find('\n'));
    rows.push_back(row);
  }

  const std::string load_after = load_average();
  std::ostringstream md;
  md << "# Speed and scale (issue 5)\n\n"
     << "Machine: " << std::thread::hardware_concurrency() << " cores; 1-minute load average "
     << load_before << " before the runs, " << load_after
     << " after (above 0 means other processes shared the cores: the wall times are then "
        "upper bounds).\n\n"
     << "fandisk (`fandisk_pmp.off`) sampled with `tools::sample_surface` (seed N), binary PLY; "
     << "the whole command `featurelines IN.ply -o lines.obj --report --threads " << o.threads
     << "` timed as a child process (wall clock, reading to writing, best of " << o.repeats
     << "). Peak RSS: the child's `ru_maxrss`; bytes/point = (peak - " << base_rss_kib / 1024
     << " MiB footprint of `featurelines --help` - 12 B/point input) / N. Step times: the "
        "library's report (Table 2).\n\n"
     << "| N | wall (s) | x prev | segmentation | G_all | MST | branches | endings+grow | gaps | "
        "clean | lib total | peak RSS (MiB) | B/point |\n"
     << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const auto& s = r.steps;
    auto st = [&](std::size_t j) { return j < s.size() ? fixed(s[j], 3) : std::string("?"); };
    const double bpp =
        (double(r.best.max_rss_kib - base_rss_kib) * 1024.0 - 12.0 * double(r.n)) / double(r.n);
    md << "| " << with_commas(r.n) << " | " << fixed(r.best.wall, 3) << " | "
       << (i > 0 ? fixed(r.best.wall / rows[i - 1].best.wall, 2) : std::string("")) << " | "
       << st(0) << " | " << st(1) << " | " << st(2) << " | " << st(3) << " | "
       << (s.size() > 5 ? fixed(s[4] + s[5], 3) : std::string("?")) << " | " << st(6) << " | "
       << st(7) << " | " << st(8) << " | " << fixed(r.best.max_rss_kib / 1024.0, 1) << " | "
       << fixed(bpp, 0) << " |\n";
  }
  md << "\nOutputs: ";
  for (const Row& r : rows) md << "\n- " << with_commas(r.n) << ": " << r.summary;
  md << "\n";

  if (o.vcm_size > 0) {
#ifdef FEATURELINES_SPEED_WITH_CGAL
    const std::size_t n = o.vcm_size;
    const auto pts = featurelines::tools::sample_surface(fandisk, n, /*seed=*/n);
    const double spacing = std::sqrt(area / double(n));
    // CGAL's edges_example.cpp radii (R = 0.2, r = 0.1 on the 6475-vertex fandisk), in
    // units of that cloud's spacing, applied to this cloud's spacing (as bench/quality.cpp).
    const double example_spacing = std::sqrt(area / double(fandisk.vertices.size()));
    const double offset_radius = 0.2 / example_spacing * spacing;
    const double convolution_radius = 0.1 / example_spacing * spacing;
    featurelines::Parameters parameters = o.parameters;
    parameters.threads = o.threads;
    double ours = 1e300;
    for (int rep = 0; rep < o.repeats; ++rep) {
      const auto t0 = Clock::now();
      const auto result = featurelines::extract_feature_lines(pts, parameters);
      ours = std::min(ours, std::chrono::duration<double>(Clock::now() - t0).count());
      if (rep == 0)
        std::printf("  ours: %zu line vertices, %zu edges\n", result.lines.n_vertices(),
                    result.lines.n_edges());
    }
    std::printf("VCM side by side at %zu points: ours %.3f s ...\n", n, ours);
    std::fflush(stdout);
    const double vcm = time_compute_vcm(pts, offset_radius, convolution_radius);
    std::printf("  compute_vcm %.3f s, ratio %.1f\n", vcm, vcm / ours);
    md << "\n## Side by side with CGAL's VCM at " << with_commas(n) << " points\n\n"
       << "One program run, the same cloud (in memory, no I/O). Ours: `extract_feature_lines`, "
       << (o.cli_flags.empty() ? std::string("default parameters")
                               : "parameters changed by --params") << ", "
       << o.threads << " threads, best of " << o.repeats << ". CGAL 5.5 `compute_vcm` (offset R = "
       << fixed(offset_radius, 4) << ", convolution r = " << fixed(convolution_radius, 4)
       << ", i.e. CGAL's edges example radii scaled to the spacing " << fixed(spacing, 4)
       << ") + `vcm_is_on_feature_edge`; CGAL runs sequentially.\n\n"
       << "| ours (s) | compute_vcm (s) | ratio |\n|---:|---:|---:|\n"
       << "| " << fixed(ours, 3) << " | " << fixed(vcm, 3) << " | " << fixed(vcm / ours, 1)
       << " x |\n";
#else
    md << "\n(CGAL not found at build time: no VCM comparison.)\n";
#endif
  }

  if (o.memory_size > 0) {
    // The memory goal at scale: one run (minutes of sampling the first time, then about
    // two seconds per million points).
    const std::size_t n = o.memory_size;
    const std::string ply = sampled_cloud(n);
    std::vector<std::string> args{o.cli, ply, "-o", o.scratch + "/lines_" + std::to_string(n) + ".obj",
                                  "--threads", std::to_string(o.threads)};
    args.insert(args.end(), o.cli_flags.begin(), o.cli_flags.end());
    const Run r = run_child(args,
                            o.scratch + "/report_" + std::to_string(n) + ".txt");
    if (r.status != 0) {
      std::fprintf(stderr, "the CLI failed on %s (status %d)\n", ply.c_str(), r.status);
      return 1;
    }
    const double gib = r.max_rss_kib / (1024.0 * 1024.0);
    std::printf("N = %zu: %.3f s, peak RSS %.2f GiB\n", n, r.wall, gib);
    const double bpp =
        (double(r.max_rss_kib - base_rss_kib) * 1024.0 - 12.0 * double(n)) / double(n);
    md << "\n## Memory at " << with_commas(n) << " points\n\n"
       << "One run of the same command (" << o.threads << " threads) on " << with_commas(n)
       << " fandisk points: peak RSS " << fixed(gib, 2) << " GiB (goal: within 4 GiB), "
       << fixed(bpp, 0) << " bytes/point above the input, wall " << fixed(r.wall, 3)
       << " s.\n";
  }

  std::cout << "\n" << md.str();
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    out << md.str();
  }
  return 0;
}
