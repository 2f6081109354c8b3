// The report of a run as JSON, for batch users and scripts: the paper's Tables 1 and 2,
// the parameters as they were used (after the automatic choices), and counts of the result.
#pragma once

#include "featurelines/parameters.h"
#include "featurelines/pipeline.h"

#include <string>

namespace featurelines {

/// Counts of the output a user checks: how many polylines, face loops, open ends.
struct LineCounts {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t polylines = 0;   ///< polylines(): chains between junctions and ends, loops
  std::size_t face_loops = 0;  ///< face_loops(): cycles that bound a surface patch
  std::size_t open_ends = 0;   ///< vertices of degree 1 (a line that stops)
  std::size_t junctions = 0;   ///< vertices of degree 3 or more
};

/// Counts the polylines, face loops, open ends and junctions of the lines.
LineCounts count_lines(const LineMesh& lines);

/// One JSON object (UTF-8, ending in a newline): "program", "version", "input",
/// "parameters" (every parameter of parameter_table() by its key, e.g. "segmentation.k",
/// as given, plus "chosen": the normal estimation actually used, the noise level measured,
/// the large-segment size used), "table1" (vertices and
/// edges per graph), "table2" (seconds per step) and "counts". Numbers are written
/// independently of the locale. `input` is the name of the input, e.g. its path.
std::string report_json(const Result& result, const Parameters& parameters,
                        const std::string& input);

}  // namespace featurelines
