// Private to the library: step 1 runs on the points reordered along a Morton curve (cache
// locality), with every tie and every list order still decided by the input indices, so
// the results mapped back are bit for bit those of the input order.
#pragma once

#include "featurelines/types.h"

#include <vector>

namespace featurelines::detail {

/// The points' indices sorted along a Morton (Z-order) curve of their bounding cube, ties
/// by index. Empty when a coordinate is not finite (then nothing is reordered).
std::vector<Index> morton_order(const std::vector<Vec3>& points);

}  // namespace featurelines::detail
