// Step 6 of Algorithm 1: G_clean (paper section 2.7).
#pragma once

#include "featurelines/feature_graph.h"

#include <vector>

namespace featurelines {

/// Parameters of step 6 (from GraphParameters of the same names).
struct CleanUpParameters {
  /// Connected components with fewer vertices than this are removed as noise. >= 0.
  int min_component_size = 5;
  /// LONG_BRANCH of the second pruning (Algorithm 2). >= 1.
  int long_branch = 5;
};

/// Removes connected components with fewer than `min_component_size` vertices, then prunes
/// short branches again (Algorithm 2) and drops the vertices this leaves isolated.
FeatureGraph clean_up(FeatureGraph graph, const CleanUpParameters& parameters);

}  // namespace featurelines
