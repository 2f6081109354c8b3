// The one description of every user parameter: its field in Parameters, its command-line
// flag, its MeshLab name, label and help, its kind, range and default. The program's
// parsing and --help, the MeshLab filter's dialog and scripts, the benchmarks' settings,
// README's table and validate() are all made from this table (parameters.cpp).
#pragma once

#include "featurelines/parameters.h"

#include <string>
#include <vector>

namespace featurelines {

enum class ParameterKind {
  integer,  ///< a whole number (a count, a seed)
  real,     ///< a finite number
  boolean,  ///< on or off; on the command line --FLAG and --no-FLAG
  choice,   ///< one of `choices`; the value is the index of the choice
};

/// Who sees a parameter first: the MeshLab filter shows the basic ones in its main dialog
/// and all of them in its "(all parameters)" variant.
enum class ParameterGroup { basic, advanced };

/// One value of a choice parameter.
struct ParameterChoice {
  const char* name;   ///< on the command line and in the benchmark, e.g. "one_ring"
  const char* label;  ///< in the MeshLab dialog, e.g. "1-ring PCA (paper)"
};

/// The description of one parameter. Values pass as double: every integer range fits in the
/// 53 bits a double holds exactly, booleans are 0 and 1, choices their index.
struct ParameterDescriptor {
  const char* key;           ///< the field of Parameters, e.g. "segmentation.k"
  const char* flag;          ///< the command-line flag without "--", e.g. "k"
  const char* meshlab_name;  ///< the <Param name> of a MeshLab script, e.g. "K"
  const char* label;         ///< the MeshLab dialog's label, short
  const char* value_name;    ///< the placeholder in --help, e.g. "DEG" (none for booleans)
  const char* section;       ///< the part of --help it is listed in, e.g. "step 1, segmentation"
  const char* help;          ///< what it does, for --help and README (a phrase, no period)
  const char* tooltip;       ///< the MeshLab tooltip: what raising or lowering it does
  ParameterKind kind;
  double min;  ///< the smallest allowed value (or just above it, see min_exclusive)
  double max;  ///< the largest allowed value
  bool min_exclusive;
  ParameterGroup group;
  std::vector<ParameterChoice> choices;  ///< for ParameterKind::choice, in enum order
  double (*get)(const Parameters&);
  void (*set)(Parameters&, double);
};

/// Every user parameter, in the order of --help and of the MeshLab dialog.
const std::vector<ParameterDescriptor>& parameter_table();

/// The parameter whose flag is `name`, or whose field name is (e.g. "alpha" or
/// "alpha_degrees"; '-' and '_' count as the same); nullptr if there is none.
const ParameterDescriptor* find_parameter(const std::string& name);

/// Throws InvalidInput unless `value` is a valid value of `d` (finite, in range, whole for
/// integers, booleans and choices). The message starts with `name` (e.g. "--k", or
/// "parameter segmentation.k") and states the range.
void check_parameter_value(const ParameterDescriptor& d, double value, const std::string& name);

/// Parses a value as written on the command line or in the benchmark's --params: a
/// 64-bit integer, a number, true/false/on/off/yes/no/1/0, or a choice name; range-checked.
/// \throw InvalidInput naming `name`, on a malformed or out-of-range value.
double parse_parameter_value(const ParameterDescriptor& d, const std::string& text,
                             const std::string& name);

/// The value as text: "15", "0.05", "true", "auto" (a choice's name).
std::string format_parameter_value(const ParameterDescriptor& d, double value);

/// The range as text, e.g. "[4, 1000]", "(0, 90]", "true or false", "auto, one_ring, ...".
std::string format_parameter_range(const ParameterDescriptor& d);

/// README's parameter table (Markdown): key, default, range, meaning. A test checks that
/// README.md holds exactly this.
std::string parameter_markdown_table();

}  // namespace featurelines
