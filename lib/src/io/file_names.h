// File-name helpers shared by the readers' and the writers' choice of format.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>

namespace featurelines::detail {

/// The extension of the last path component, lower-cased, without the dot ("" if none).
inline std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace featurelines::detail
