// Step 6 of Algorithm 1: G_clean (section 2.7).
#include "featurelines/clean_up.h"

#include "featurelines/errors.h"
#include "featurelines/prune_branches.h"

#include <vector>

namespace featurelines {

FeatureGraph clean_up(FeatureGraph graph, const CleanUpParameters& parameters) {
  const int min_component_size = parameters.min_component_size;
  const int long_branch = parameters.long_branch;
  if (min_component_size < 0) throw InvalidInput("clean_up: min_component_size must be >= 0");
  if (long_branch < 1) throw InvalidInput("clean_up: LONG_BRANCH must be >= 1");
  // Small components are noise.
  std::size_t count = 0;
  const std::vector<Index> component = connected_components(graph, &count);
  std::vector<Index> component_size(count, 0);
  const std::vector<Index> present = graph.vertices();
  for (Index v : present) ++component_size[component[v]];
  for (Index v : present)
    if (component_size[component[v]] < static_cast<std::size_t>(min_component_size))
      graph.remove_vertex(v);
  // Growing and connecting may have made new short branches: prune again, then drop the
  // vertices the pruning left isolated (there is no grow step after this one).
  graph = prune_short_branches(std::move(graph), long_branch);
  for (Index v : graph.vertices())
    if (graph.degree(v) == 0) graph.remove_vertex(v);
  return graph;
}

}  // namespace featurelines
