// The parameters of the whole pipeline: the options of each stage, aggregated.
//
// Each stage's header owns its options (segmentation.h, graph_parameters.h, polish.h);
// this struct only gathers them, plus the one number two stages share. The user-facing
// description of every field (flag, MeshLab name, range, help) is the table in
// parameter_table.h, which also drives validate().
#pragma once

#include "featurelines/graph_parameters.h"
#include "featurelines/polish.h"
#include "featurelines/segmentation.h"

namespace featurelines {

/// All parameters of Algorithm 1.
struct Parameters {
  SegmentationParameters segmentation;  ///< step 1 (and the switch of step 1b)
  GraphParameters graph;                ///< steps 2 to 6
  PolishParameters polish;              ///< step 7, ours
  /// Where the two smooth patches on either side meet at less than this angle (degrees,
  /// between their normals), there is no sharp crease. Shared by the two steps of ours so
  /// that they agree on what a crease is: step 1b peels only boundaries at least this sharp,
  /// step 7 drops line vertices on shallower creases. 21: the shallow-crease test shape has
  /// a 25-degree crease that must be found (README, "The choices").
  double min_crease_angle_degrees = 21.0;
  /// Worker threads for the per-point work; 0 means all cores. The result does not
  /// depend on it.
  int threads = 0;
  /// Ours (issue 12): also return the border of the scanned region as lines
  /// (Result::border_lines).
  bool border_lines = false;
};

/// The paper's method as the paper describes it (--paper; the MeshLab filter's "The paper's
/// method"): our steps off (1b, outliers, scan lines, 7), and every open choice of the
/// paper taken the way its text, figures and Table 1 suggest. Each choice is in
/// parameters.cpp with the sentence of the paper it rests on; the parameters the paper
/// gives no value for (k, alpha, beta, the seed, the smallest component) keep our
/// defaults. bench/results/paper_tables.md compares its graph sizes with Table 1.
Parameters paper_parameters();

/// Checks every parameter against its range (the ranges of parameter_table.h, and those of
/// the library-only fields of PolishParameters).
/// \throw InvalidInput naming the first parameter out of range, with its range.
void validate(const Parameters& parameters);

}  // namespace featurelines
