// Private to the library: the checks of step 1's input, which the pipeline also runs on a
// cloud before it moves and scales it (the float resolution of the coordinates is that of
// the cloud as given).
#pragma once

#include "featurelines/segmentation.h"
#include "featurelines/types.h"

#include <vector>

namespace featurelines::detail {

/// Throws InvalidInput on bad step-1 parameters, an empty cloud, fewer than k+1 points, a
/// non-finite coordinate, or a cloud without two dimensions of spread (all points equal,
/// or collinear up to the rounding of their coordinates).
void check_segmentation_input(const std::vector<Vec3>& points,
                              const SegmentationParameters& parameters);

}  // namespace featurelines::detail
