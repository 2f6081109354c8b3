// What the MeshLab filters show: their names, descriptions and parameter lists, made from the
// library's parameter table (featurelines/parameter_table.h). Plain C++ without MeshLab or
// Qt, so that the shipped scripts (samples/*.mlx) are generated and checked by a test that
// needs neither (plugin/tests/make_mlx.cpp).
#pragma once

#include <featurelines/parameter_table.h>

#include <string>
#include <vector>

namespace featurelines::meshlab {

/// The two filters: the few parameters a user tunes, and every parameter. Both run the same
/// library call; the first leaves the advanced parameters at their defaults.
enum class FilterVariant { basic, all_parameters };

const char* filter_name(FilterVariant variant);
/// The dialog's description: short, so that the dialog fits a 1366x768 screen.
const char* filter_info(FilterVariant variant);
/// The name of the layer the filters add.
const char* line_layer_name();

/// The filter's own parameter, not the library's: colour the input points by segment.
struct ColorBySegmentParameter {
  static constexpr const char* name = "ColorBySegment";
  static constexpr const char* label = "Colour points by segment";
  static constexpr const char* tooltip =
      "Colours the input layer's points by segment (each segment its own colour, the small "
      "segments, i.e. the feature candidates, in red) and stores the segment id as vertex "
      "quality. Off leaves the input layer unchanged.";
  static constexpr bool default_value = true;
};

/// The filter's switch to the paper's method: the run starts from the library's preset
/// featurelines::paper_parameters() (the CLI's --paper). The parameters the preset sets
/// (normal estimation, our extra steps, ...) then take the preset's values whatever the
/// dialog says; the others (k, alpha, beta, ...) the dialog's.
struct PaperMethodParameter {
  static constexpr const char* name = "PaperMethod";
  static constexpr const char* label = "The paper's method (preset)";
  static constexpr const char* tooltip =
      "Runs the method exactly as the paper describes it (the command line's --paper): "
      "1-ring normals, the plain mean segment size, nearest large neighbours, no edge "
      "limit, and none of our extra steps (shallow creases, outliers, scan lines, "
      "polishing). The parameters it sets ignore the dialog; the others (neighbours, "
      "angles, ...) still count.";
  static constexpr bool default_value = false;
};

/// Whether the paper's preset sets this parameter (its value there is not the default):
/// with PaperMethod on, the dialog's value of such a parameter is not used.
bool paper_preset_sets(const ParameterDescriptor& d);

/// The parameters of a run: the defaults, or the paper's preset, with the dialog's
/// `values` (one per filter_parameters(variant), in order) applied to the parameters the
/// preset leaves alone. \throw InvalidInput naming the label of a value out of range.
Parameters filter_run_parameters(FilterVariant variant, bool paper_method,
                                 const std::vector<double>& values);

/// The library parameters of a filter's dialog, in the table's order.
std::vector<const ParameterDescriptor*> filter_parameters(FilterVariant variant);

/// A MeshLab 2020.09 filter script (.mlx) that runs the filter with every one of its
/// parameters at its default: meshlabserver 2020.09 aborts on a script that leaves one out.
/// With `paper_method`, the same script with PaperMethod on (samples/feature_lines_paper.mlx).
std::string filter_script(FilterVariant variant, bool paper_method = false);

}  // namespace featurelines::meshlab
