// Private to the library: one reader per point-cloud format, all on the bounded Input.
// Each returns the points (normals if the file has real ones) and a description; each
// throws IoError through Input::fail for anything it cannot read exactly.
#pragma once

#include "featurelines/io.h"
#include "io/readers/input.h"

namespace featurelines::detail {

PointCloud read_ply(Input& in);
PointCloud read_off(Input& in);
PointCloud read_obj(Input& in);

/// The text layouts: .xyz and .txt (whitespace), .pts (a count line before each block),
/// .csv (',' or ';' between values).
enum class TextFlavour { kXyz, kPts, kCsv };
PointCloud read_text(Input& in, TextFlavour flavour, const std::string& columns);

PointCloud read_las(Input& in);

/// A coordinate read from a binary field must be a finite float; the error names the record.
void check_binary_coordinate(const Input& in, double value, const char* what,
                             std::uint64_t record);

}  // namespace featurelines::detail
