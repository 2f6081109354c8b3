// Plain text clouds, one point per line: .xyz and .txt (values between spaces or tabs),
// .pts (a line with the point count before each block), .csv (',' or ';' between values).
// The columns come from the caller, from a header line naming them, or from the values:
// x y z first; three further columns are taken as normals only if they are unit length on
// every line; anything else is read, checked and not used.
#include "io/readers/readers.h"

#include "featurelines/errors.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>

namespace featurelines::detail {
namespace {

constexpr int kUnused = -1;
constexpr std::size_t kMaxColumns = 256;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The role of a named column: 0-2 x y z, 3-5 nx ny nz, kUnused otherwise.
int role_of(const std::string& name) {
  static const char* const kRoles[6][4] = {{"x", "", "", ""},
                                           {"y", "", "", ""},
                                           {"z", "", "", ""},
                                           {"nx", "normal_x", "normalx", "n_x"},
                                           {"ny", "normal_y", "normaly", "n_y"},
                                           {"nz", "normal_z", "normalz", "n_z"}};
  for (int r = 0; r < 6; ++r)
    for (const char* alias : kRoles[r])
      if (*alias != '\0' && name == alias) return r;
  return kUnused;
}

// Roles for named columns; "" if x, y and z are not each named once (and nx ny nz all or
// none). `names` are lower case.
std::string roles_from_names(const std::vector<std::string>& names, std::vector<int>& roles) {
  roles.assign(names.size(), kUnused);
  int seen[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int r = role_of(names[i]);
    roles[i] = r;
    if (r != kUnused && ++seen[r] > 1) return "the column " + quoted(names[i]) + " is named twice";
  }
  for (int r = 0; r < 3; ++r)
    if (seen[r] == 0) return std::string("no column is named '") + "xyz"[r] + "'";
  const int normals = seen[3] + seen[4] + seen[5];
  if (normals != 0 && normals != 3) return "of nx ny nz only some columns are named";
  return "";
}

bool unit_length(float x, float y, float z) {
  const double n2 = double(x) * x + double(y) * y + double(z) * z;
  return std::fabs(n2 - 1.0) <= 0.02;  // |n| within 1 %: normals written with 3 decimals pass
}

struct Candidate {  // three adjacent columns that may be normals
  std::size_t first;
  bool alive = true;
  std::vector<Vec3> normals;
};

}  // namespace

PointCloud read_text(Input& in, TextFlavour flavour, const std::string& columns) {
  const char* const kind =
      flavour == TextFlavour::kPts ? "PTS text" : flavour == TextFlavour::kCsv ? "CSV text" : "text";
  std::vector<int> roles;          // per column, once known
  std::vector<std::string> names;  // per column, from the caller or a header
  std::string source;              // how the columns were chosen
  if (!columns.empty()) {
    std::string list = columns;
    std::replace(list.begin(), list.end(), ',', ' ');
    std::vector<std::string_view> w;
    split_words(list, w);
    for (std::string_view word : w) names.push_back(lower(word));
    const std::string problem = roles_from_names(names, roles);
    if (!problem.empty())
      throw InvalidInput("the text columns '" + columns + "' cannot be used: " + problem + ".");
    source = "as chosen";
  }

  // The separator, from the first line that is not a comment: in .csv ';' if there is one,
  // else ','; in the others white space, unless the line is one word with ',' or ';' in it
  // ("1,2,3"; but "1,5 2 3" stays a bad number, not a comma-separated line).
  char separator = '\0';  // not yet known
  std::vector<std::string_view> w;
  auto split = [&](std::string_view line) {
    if (separator == '\0') {
      bool semicolon = line.find(';') != std::string_view::npos;
      bool comma = line.find(',') != std::string_view::npos;
      if (flavour != TextFlavour::kCsv) {
        split_words(line, w);
        if (w.size() != 1) comma = semicolon = false;
      }
      separator = semicolon ? ';' : comma ? ',' : ' ';
    }
    if (separator == ' ') {
      split_words(line, w);
      return;
    }
    w.clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t end = std::min(line.find(separator, start), line.size());
      std::string_view field = line.substr(start, end - start);
      while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
      while (!field.empty() && (field.back() == ' ' || field.back() == '\t')) field.remove_suffix(1);
      w.push_back(field);
      if (end == line.size()) break;
      start = end + 1;
    }
  };

  PointCloud cloud;
  std::vector<Candidate> candidates;
  std::size_t width = 0;  // values per line, fixed by the first data line
  bool header_allowed = true;
  // .pts: the count line before the current block, its line number and the points since.
  std::optional<std::uint64_t> block_count;
  std::uint64_t block_line = 0, block_points = 0, blocks = 0;
  auto close_block = [&]() {
    if (block_count && block_points != *block_count)
      in.fail("the count line " + std::to_string(block_line) + " announces " +
              std::to_string(*block_count) + " points but " + std::to_string(block_points) +
              " follow");
  };

  std::string_view line;
  float values[kMaxColumns];
  while (in.next_line(line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    std::size_t first = 0;
    while (first < line.size() && (line[first] == ' ' || line[first] == '\t')) ++first;
    if (first == line.size()) continue;  // blank or comment
    const bool slashes = line.compare(first, 2, "//") == 0;  // CloudCompare's header
    split(slashes ? line.substr(first + 2) : line);
    if (w.empty() || (w.size() == 1 && w[0].empty())) continue;

    // A .pts count line: one integer alone.
    std::uint64_t count = 0;
    if (flavour == TextFlavour::kPts && w.size() == 1 && parse_count(w[0], count)) {
      close_block();
      block_count = count;
      block_line = in.line_number();
      block_points = 0;
      ++blocks;
      continue;
    }
    // A header has no number at all ("1,5 2 3" is a bad line, not a header).
    const bool numeric = std::any_of(w.begin(), w.end(), [](std::string_view word) {
      float probe = 0;
      return parse_float(word, probe) != NumberProblem::kNotANumber;
    });
    if (header_allowed && (slashes || !numeric)) {
      // A header line naming the columns.
      std::vector<std::string> header;
      for (std::string_view word : w) header.push_back(lower(word));
      std::vector<int> header_roles;
      const std::string problem = roles_from_names(header, header_roles);
      if (!problem.empty())
        in.fail_line("expected numbers, or a header line naming the x, y and z columns, found " +
                     quoted(line.substr(first)) + " (" + problem + ")");
      if (names.empty()) {
        names = header;
        roles = header_roles;
        source = "named by the header line";
      }
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (w.size() > kMaxColumns)
      in.fail_line("more than " + std::to_string(kMaxColumns) + " values on a line");
    if (width == 0) {
      width = w.size();
      if (!names.empty() && width != names.size())
        in.fail_line(std::to_string(width) + " values, but " + std::to_string(names.size()) +
                     " columns are " + source);
      if (width < 3)
        in.fail_line("expected 3 numbers (x y z) or more, found " + std::to_string(width));
      if (names.empty())
        for (std::size_t c = 3; c + 3 <= width && c <= 8; ++c) candidates.push_back(Candidate{c, true, {}});
    } else if (w.size() != width) {
      in.fail_line(std::to_string(w.size()) + " values, but the earlier lines have " +
                   std::to_string(width));
    }
    for (std::size_t c = 0; c < width; ++c) {
      const NumberProblem problem = parse_float(w[c], values[c]);
      const bool used = c < 3 || roles.empty() || roles[c] != kUnused;
      if (problem != NumberProblem::kNone && (used || problem != NumberProblem::kNotFinite))
        in.fail_line(number_message(problem, w[c]));
    }
    if (roles.empty()) {
      cloud.points.emplace_back(values[0], values[1], values[2]);
      for (Candidate& k : candidates) {
        if (!k.alive) continue;
        const float* n = values + k.first;
        if (unit_length(n[0], n[1], n[2])) {
          k.normals.emplace_back(n[0], n[1], n[2]);
        } else {
          k.alive = false;
          k.normals = {};
        }
      }
    } else {
      float v[6] = {0, 0, 0, 0, 0, 0};
      for (std::size_t c = 0; c < width; ++c)
        if (roles[c] != kUnused) v[roles[c]] = values[c];
      const bool normals = std::find(roles.begin(), roles.end(), 3) != roles.end();
      if (normals && !unit_length(v[3], v[4], v[5]))
        in.fail_line("the normal columns (nx ny nz) are not unit length here (length " +
                     std::to_string(std::sqrt(double(v[3]) * v[3] + double(v[4]) * v[4] +
                                              double(v[5]) * v[5])) +
                     "), so they are not normals");
      cloud.points.emplace_back(v[0], v[1], v[2]);
      if (normals) cloud.normals.emplace_back(v[3], v[4], v[5]);
    }
    if (cloud.points.size() > std::numeric_limits<std::uint32_t>::max())
      in.fail_line("more than 4294967295 points");
    ++block_points;
  }
  close_block();

  // Describe what each column became.
  std::string layout;
  if (!roles.empty()) {
    std::string unused;
    for (std::size_t c = 0; c < names.size(); ++c) {
      layout += (c ? " " : "") + names[c];
      if (roles[c] == kUnused) unused += (unused.empty() ? "" : " ") + names[c];
    }
    layout += " (" + source;
    if (!cloud.normals.empty()) layout += "; nx ny nz are unit length: taken as normals";
    if (!unused.empty()) layout += "; not used: " + unused;
    layout += ")";
  } else if (width > 0) {
    const Candidate* normals = nullptr;
    for (const Candidate& k : candidates)
      if (k.alive && !k.normals.empty()) {
        normals = &k;
        break;
      }
    const std::string range = normals ? std::to_string(normals->first + 1) + "-" +
                                            std::to_string(normals->first + 3)
                                      : std::string();
    if (normals) {
      cloud.normals = normals->normals;
      layout = std::to_string(width) + " columns: x y z, normals in columns " + range +
               " (unit length on every line)";
      if (width > 6) layout += ", " + std::to_string(width - 6) + " other columns not used";
    } else if (width == 3) {
      layout = "3 columns: x y z";
    } else if (width == 4) {
      layout = "4 columns: x y z and one not used (intensity?)";
    } else {
      layout = std::to_string(width) + " columns: x y z and " + std::to_string(width - 3) +
               " not used (no three of them are unit length, so no normals" +
               (width == 6 ? ": colours r g b?" : width == 7 ? ": intensity r g b?" : "") + ")";
    }
  }
  cloud.description = std::string(kind) + ": " + std::to_string(cloud.points.size()) +
                      " points" + (width == 0 ? std::string() : ", " + layout) +
                      (separator != ' ' && separator != '\0'
                           ? std::string(", separated by '") + separator + "'"
                           : "") +
                      (blocks > 1 ? ", in " + std::to_string(blocks) + " blocks" : "");
  return cloud;
}

}  // namespace featurelines::detail
