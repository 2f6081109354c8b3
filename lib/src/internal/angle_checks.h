// Private to the library: the check of a threshold angle, shared by the stages that take one.
#pragma once

#include "featurelines/errors.h"

#include <sstream>
#include <string>

namespace featurelines::detail {

/// Throws InvalidInput unless 0 < degrees <= 90; the message names the angle and shows it as
/// "90.5", not std::to_string's "90.500000".
inline void check_threshold_angle(double degrees, const char* name) {
  if (degrees > 0 && degrees <= 90) return;
  std::ostringstream text;
  text << "the threshold angle " << name << " = " << degrees << " degrees is outside (0, 90]";
  throw InvalidInput(text.str());
}

}  // namespace featurelines::detail
