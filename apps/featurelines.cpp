// featurelines: closed sharp feature lines of a point cloud, from the command line.
// The program only parses flags, reads, calls the library and writes: no algorithm here.
#include "featurelines/errors.h"
#include "featurelines/io.h"
#include "featurelines/output_files.h"
#include "featurelines/parameter_table.h"
#include "featurelines/pipeline.h"
#include "featurelines/report_json.h"
#include "featurelines/version.h"
#include "featurelines/write_lines.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fl = featurelines;
using featurelines::Parameters;

/// The text of one option in --help: "  --k N" padded to the help column (or on a line of
/// its own when longer), then the help wrapped into lines of at most 92 characters.
std::string option_text(const std::string& option, const std::string& help) {
  constexpr std::size_t kColumn = 29, kWidth = 92;
  std::vector<std::string> lines;
  std::string current;
  for (std::size_t start = 0; start < help.size();) {
    std::size_t stop = help.find(' ', start);
    if (stop == std::string::npos) stop = help.size();
    const std::string word = help.substr(start, stop - start);
    if (!current.empty() && kColumn + current.size() + 1 + word.size() > kWidth) {
      lines.push_back(current);
      current.clear();
    }
    current += (current.empty() ? "" : " ") + word;
    start = stop + 1;
  }
  if (!current.empty()) lines.push_back(current);
  const std::string indent(kColumn, ' ');
  std::string text = "  " + option;
  text += text.size() < kColumn ? std::string(kColumn - text.size(), ' ') : "\n" + indent;
  for (std::size_t i = 0; i < lines.size(); ++i) text += (i == 0 ? "" : "\n" + indent) + lines[i];
  return text + "\n";
}

/// The usage text. The parameters and their defaults come from the library's table
/// (featurelines/parameter_table.h), never hard-coded here.
std::string usage() {
  std::string text =
      "usage: featurelines INPUT [-o LINES.obj] [options]\n"
      "\n"
      "Finds the closed sharp feature lines of a point cloud (Demarsin et al. 2005).\n"
      "INPUT: .ply, .off, .obj (the vertices are the points), .las (uncompressed),\n"
      "       or text .xyz/.txt/.pts/.csv (\"x y z\" per line and further columns:\n"
      "       normals if unit length, intensity, colours; a header may name them).\n"
      "\n"
      "input:\n" +
      option_text("--columns LIST",
                  "text input only: what each column is, e.g. \"x y z nx ny nz\" or "
                  "\"x,y,z,-,r,g,b\" (\"-\" or another name: not used; nx ny nz must be unit "
                  "length); default: named by a header line, or detected") +
      "output:\n" +
      option_text("-o, --output FILE",
                  "the feature lines, in the format of the extension: .obj (one l record per "
                  "polyline), .ply (vertex and edge elements), .dxf (3D polylines); - = "
                  "standard output") +
      option_text("--output-format obj|ply|dxf", "the format of -o whatever its name (obj for -)") +
      option_text("--report", "print the paper's Table 1 (graph sizes) and Table 2 (times)") +
      option_text("--report-json FILE",
                  "the tables, the parameters used and counts of the result as JSON; - = "
                  "standard output") +
      option_text("--borders FILE",
                  "also the border of the scanned region (view edge, holes, occlusions) as "
                  "lines, in the format of the extension") +
      option_text("--segments-ply FILE",
                  "the points coloured by segment (binary PLY): smooth (large) segments in "
                  "random colours, small ones black") +
      "parameters:\n" +
      option_text("--paper",
                  "the paper's method: start from the paper's preset (our steps 1b and 7, "
                  "the outlier test and the scan-line neighbourhoods off, 1-ring normals, "
                  "the plain mean size, nearest large neighbours, no edge limit; README, "
                  "\"The paper's method\"); every other parameter flag given, before or "
                  "after it, still sets its parameter");
  const Parameters defaults;
  std::string section;
  for (const fl::ParameterDescriptor& d : fl::parameter_table()) {
    if (section != d.section) {
      section = d.section;
      text += section + ":\n";
    }
    const std::string default_text = fl::format_parameter_value(d, d.get(defaults));
    std::string option = "--" + std::string(d.flag);
    if (d.kind == fl::ParameterKind::boolean) {
      option += ", --no-" + std::string(d.flag);
      text += option_text(option, std::string(d.help) + " (default " +
                                      (default_text == "true" ? "on" : "off") + ")");
      continue;
    }
    if (d.kind == fl::ParameterKind::choice) {
      std::string names;
      for (const fl::ParameterChoice& c : d.choices) names += (names.empty() ? "" : "|") + std::string(c.name);
      option += " " + names;
    } else {
      option += " " + std::string(d.value_name);
    }
    // A choice's values are on the option's line already; a number's range is not.
    const std::string range =
        d.kind == fl::ParameterKind::choice ? "" : ", " + fl::format_parameter_range(d);
    text += option_text(option, std::string(d.help) + " (default " + default_text + range + ")");
  }
  text += "messages:\n" +
          option_text("-q, --quiet", "print nothing but errors (and what --report asks for)") +
          option_text("-v, --verbose",
                      "also print the parameters used and Tables 1 and 2 on stderr") +
          option_text("--version", "print the version and exit") +
          option_text("-h, --help", "this text") +
          "\nProgress goes to stderr: one updated line on a terminal, one line per step "
          "otherwise.\n"
          "Exit status: 0 on success, 1 on an error (message on stderr), 2 on bad flags.\n";
  return text;
}

struct UsageError {
  std::string message;
};

enum class Verbosity { quiet, normal, verbose };

struct Options {
  std::string input;
  std::string output;
  std::string segments_ply;
  std::string borders;  ///< --borders: the border of the scanned region as lines
  std::string report_json;
  std::string output_format;
  std::string columns;  // the text columns, "" = detect
  bool report = false;
  bool help = false;
  bool version = false;
  Verbosity verbosity = Verbosity::normal;
  Parameters parameters;
};

/// A parameter flag as given: applied after the preset (--paper or the defaults), so that
/// a flag overrides the preset wherever it stands on the command line.
struct ParameterValue {
  const fl::ParameterDescriptor* descriptor;
  double value;
};

Options parse(int argc, char** argv) {
  Options o;
  bool paper = false;
  std::vector<ParameterValue> given;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      o.help = true;
      return o;
    }
    if (arg == "--version") {
      o.version = true;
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
    const auto no_value = [&] {
      if (has_inline_value) throw UsageError{arg + " takes no value"};
    };
    const auto next_value = [&] {
      if (!has_inline_value) {
        if (i + 1 >= argc) throw UsageError{arg + " needs a value"};
        value = argv[++i];
      }
      return value;
    };
    if (arg == "--paper") {
      no_value();
      paper = true;
    } else if (arg == "--report") {
      no_value();
      o.report = true;
    } else if (arg == "-q" || arg == "--quiet") {
      no_value();
      o.verbosity = Verbosity::quiet;
    } else if (arg == "-v" || arg == "--verbose") {
      no_value();
      o.verbosity = Verbosity::verbose;
    } else if (arg == "-o" || arg == "--output") {
      o.output = next_value();
    } else if (arg == "--segments-ply") {
      o.segments_ply = next_value();
    } else if (arg == "--borders") {
      o.borders = next_value();
    } else if (arg == "--report-json") {
      o.report_json = next_value();
    } else if (arg == "--output-format") {
      o.output_format = next_value();
      if (o.output_format != "obj" && o.output_format != "ply" && o.output_format != "dxf")
        throw UsageError{"--output-format expects obj, ply or dxf, got '" + o.output_format + "'"};
    } else if (arg == "--columns") {
      o.columns = next_value();
    } else {
      // A parameter of the library's table: --FLAG VALUE, or --FLAG / --no-FLAG for a
      // boolean (--FLAG=VALUE for any).
      const bool negated = arg.rfind("--no-", 0) == 0;
      const std::string name = arg.substr(negated ? 5 : 2);
      const fl::ParameterDescriptor* d = nullptr;
      if (arg.rfind("--", 0) == 0)
        for (const fl::ParameterDescriptor& entry : fl::parameter_table())
          if (name == entry.flag) d = &entry;
      if (d == nullptr || (negated && d->kind != fl::ParameterKind::boolean))
        throw UsageError{"unknown option '" + arg + "'"};
      try {
        if (d->kind == fl::ParameterKind::boolean && !has_inline_value) {
          given.push_back({d, negated ? 0.0 : 1.0});
        } else if (negated) {
          throw UsageError{arg + " takes no value"};
        } else {
          given.push_back({d, fl::parse_parameter_value(*d, next_value(), "--" + name)});
        }
      } catch (const fl::InvalidInput& e) {
        throw UsageError{e.what()};
      }
    }
  }
  o.parameters = paper ? fl::paper_parameters() : Parameters{};
  for (const ParameterValue& v : given) v.descriptor->set(o.parameters, v.value);
  o.parameters.border_lines = !o.borders.empty();
  if (o.input.empty()) throw UsageError{"no input file"};
  if (o.output.empty() && !o.report && o.segments_ply.empty() && o.report_json.empty() &&
      o.borders.empty())
    throw UsageError{
        "nothing to do: give -o FILE, --report, --report-json FILE or --segments-ply FILE"};
  return o;
}

/// A colour per segment id, stable across runs (segment_hash), kept light so the black
/// feature candidates stand out.
featurelines::Rgb segment_color(featurelines::Index segment) {
  const std::uint64_t z = featurelines::segment_hash(segment);
  return {static_cast<std::uint8_t>(80 + (z & 0xff) % 176),
          static_cast<std::uint8_t>(80 + ((z >> 8) & 0xff) % 176),
          static_cast<std::uint8_t>(80 + ((z >> 16) & 0xff) % 176)};
}

// Writes `bytes` to the temporary file of an output; messages name the user's file.
void write_output(const std::string& temporary, const std::string& target,
                  const std::string& bytes) {
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) throw fl::IoError("cannot open '" + target + "' for writing.");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw fl::IoError("error while writing '" + target + "' (disk full?).");
}

/// Writes to standard output; a failed write (a closed pipe, a full disk, /dev/full) is an
/// error like any other, not a silent success.
void write_stdout(const std::string& bytes) {
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size())
    throw fl::IoError("cannot write to standard output.");
}

int run(const Options& o) {
  // The outputs are checked and created (as temporary files beside their targets) before
  // the run, so a bad path fails at once; they are renamed into place only once everything,
  // standard output included, has been written. On any error none of them is left.
  const int to_stdout = (o.output == "-") + (o.report_json == "-") + (o.segments_ply == "-");
  if (to_stdout > 1)
    throw fl::InvalidInput(
        "only one of -o, --report-json and --segments-ply can be '-' (standard output).");
  const fl::LineFormat format =
      !o.output_format.empty() ? fl::line_format_from_name(o.output_format)
      : o.output == "-" || o.output.empty() ? fl::LineFormat::obj
                                            : fl::line_format_of_path(o.output);
  fl::OutputFiles files({o.input});
  auto add = [&files](const std::string& target, const char* what) {
    return target.empty() || target == "-" ? target : files.add(target, what);
  };
  const std::string lines_file = add(o.output, "the lines (-o)");
  const std::string segments_file = add(o.segments_ply, "the segments (--segments-ply)");
  const std::string json_file = add(o.report_json, "the report (--report-json)");
  if (o.borders == "-") throw fl::InvalidInput("--borders needs a file name, not '-'.");
  const std::string borders_file = add(o.borders, "the border lines (--borders)");
  const fl::LineFormat borders_format =
      o.borders.empty() ? fl::LineFormat::obj : fl::line_format_of_path(o.borders);
  // What is for the user goes to standard output, unless that carries data.
  std::string text;
  FILE* const text_stream = to_stdout ? stderr : stdout;

  featurelines::ReadOptions read_options;
  read_options.text_columns = o.columns;
  const featurelines::PointCloud cloud = featurelines::read_point_cloud(o.input, read_options);
  if (o.verbosity != Verbosity::quiet)
    std::fprintf(text_stream, "read '%s': %s\n", o.input.c_str(), cloud.description.c_str());
  if (o.parameters.segmentation.normals == featurelines::NormalEstimation::input &&
      cloud.normals.empty())
    throw featurelines::InvalidInput("'" + o.input +
                                     "' has no normals, which --normals input needs.");

  if (o.verbosity == Verbosity::verbose) {
    std::string used;
    for (const fl::ParameterDescriptor& d : fl::parameter_table())
      used += std::string(used.empty() ? "" : " ") + d.flag + "=" +
              fl::format_parameter_value(d, d.get(o.parameters));
    std::fprintf(stderr, "featurelines: parameters: %s\n", used.c_str());
  }

  // Progress on stderr: on a terminal one line, rewritten in place and cleared at the end;
  // otherwise (a log, a pipe) one line per step, so that a log shows where a run stopped.
  featurelines::Progress progress;
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (o.verbosity != Verbosity::quiet)
    progress = [terminal](double fraction, const char* step) {
      const int percent = static_cast<int>(std::lround(100 * fraction));
      if (terminal)
        std::fprintf(stderr, "\r[%3d%%] %-40s", percent, step);
      else
        std::fprintf(stderr, "featurelines: [%3d%%] %s\n", percent, step);
      std::fflush(stderr);
      return true;
    };
  featurelines::Result result;
  try {
    result = featurelines::extract_feature_lines(
        cloud.points, o.parameters, progress, cloud.normals.empty() ? nullptr : &cloud.normals);
  } catch (const featurelines::InvalidInput& e) {
    // The library's sentence is about the cloud; the user also needs to know which file.
    throw featurelines::InvalidInput("'" + o.input + "': " + e.what());
  }
  if (progress && terminal) std::fprintf(stderr, "\r%-47s\r", "");

  std::string data_for_stdout;  // at most one output goes to standard output
  if (!o.output.empty()) {
    std::ostringstream bytes;
    fl::write_lines(bytes, result.lines, format);
    if (o.output == "-")
      data_for_stdout = bytes.str();
    else
      write_output(lines_file, o.output, bytes.str());
  }
  if (!o.borders.empty()) {
    std::ostringstream bytes;
    fl::write_lines(bytes, result.border_lines, borders_format);
    write_output(borders_file, o.borders, bytes.str());
  }
  if (!o.segments_ply.empty()) {
    std::vector<featurelines::Rgb> colors(cloud.points.size());
    for (std::size_t i = 0; i < colors.size(); ++i) {
      const auto s = result.segment_of_point[i];
      colors[i] = s < result.segment_is_large.size() && result.segment_is_large[s]
                      ? segment_color(s)
                      : featurelines::Rgb{0, 0, 0};
    }
    // Standard output as a file: the PLY writer takes a path (nothing else is on stdout).
    featurelines::write_colored_point_cloud_ply(
        o.segments_ply == "-" ? "/dev/stdout" : segments_file, cloud.points, colors);
  }
  if (!o.report_json.empty()) {
    const std::string json = fl::report_json(result, o.parameters, o.input);
    if (o.report_json == "-")
      data_for_stdout = json;
    else
      write_output(json_file, o.report_json, json);
  }

  if (o.verbosity != Verbosity::quiet) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%zu points, %zu segments (%zu small): %zu line vertices, %zu line edges",
                  result.report.point_count, result.report.segment_count,
                  result.report.small_segment_count, result.lines.n_vertices(),
                  result.lines.n_edges());
    text += line;
    if (!o.output.empty()) text += " -> " + (o.output == "-" ? "standard output" : o.output);
    text += '\n';
  }
  if (o.verbosity == Verbosity::verbose && !o.report)
    std::fprintf(stderr, "%s\n%s", featurelines::format_table1(result.report).c_str(),
                 featurelines::format_table2(result.report).c_str());
  if (o.report)
    text += "\n" + featurelines::format_table1(result.report) + "\n" +
            featurelines::format_table2(result.report);
  if (to_stdout) {
    std::fputs(text.c_str(), stderr);
    write_stdout(data_for_stdout);
  } else {
    write_stdout(text);
  }
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw fl::IoError("cannot write to standard output.");
  files.commit();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const UsageError& e) {
    // One line, not the whole usage: the message is what the user needs to see.
    std::fprintf(stderr, "featurelines: %s (see featurelines --help)\n", e.message.c_str());
    return 2;
  }
  if (options.version) {
    std::printf("featurelines %s\n", featurelines::version_string);
    return 0;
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
