// Step 1b (ours): crease boundaries between large segments. See peel_boundaries.h.
#include "featurelines/peel_boundaries.h"

#include "featurelines/errors.h"

#include "internal/block_gather.h"
#include "internal/geometry.h"
#include "internal/rings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace featurelines {
namespace {

// Adds n to the running sum, oriented like it (normals are unoriented).
void add_oriented(Vec3& sum, const Vec3& n) {
  sum += (sum | n) < 0 ? -n : n;
}

}  // namespace

std::size_t peel_crease_boundaries(const IndexLists& one_rings, const std::vector<Vec3>& normals,
                                   const BoundaryPeelingParameters& parameters,
                                   Segmentation& segmentation) {
  std::vector<Index>& segment_of = segmentation.segment_of_point;
  const std::size_t n = segment_of.size();
  if (one_rings.size() != n || normals.size() != n)
    throw InvalidInput("peel_crease_boundaries: one 1-ring and one normal per point is needed");
  if (parameters.rings < 1) throw InvalidInput("peel_crease_boundaries: rings must be >= 1");
  const std::vector<Index> size = segmentation.segment_size;  // before peeling
  auto large = [&](Index s) { return size[s] >= parameters.large_segment_size; };
  const double max_cos = std::cos(detail::radians(parameters.min_crease_angle_degrees));

  constexpr Index kNone = ~Index(0);
  // The scan reads the labels only, so the points are tested in parallel, in blocks whose
  // peeled points are then taken in block order: the same list for any thread count. Per
  // thread: the points met within `rings` steps of p (a few dozen, so a list does).
  struct RingScratch {
    std::vector<Index> visited, frontier, next;
  };
  std::vector<std::vector<Index>> peeled_in_block = detail::gather_per_block<Index>(
      n, [] { return RingScratch(); },
      [&](std::size_t first, std::size_t last, std::vector<Index>& peeled_here,
          RingScratch& scratch) {
        std::vector<Index>& visited = scratch.visited, &frontier = scratch.frontier,
                          &next = scratch.next;
        for (Index p = Index(first); p < Index(last); ++p) {
          const Index a = segment_of[p];
          if (!large(a)) continue;
          Index b = kNone;  // the other large segment this point borders, the smallest id
          for (Index q : one_rings[p]) {
            const Index s = segment_of[q];
            if (s != a && large(s) && s < b) b = s;
          }
          if (b == kNone) continue;
          // Each side's normal near p: the mean over its points within `rings` 1-ring steps.
          Vec3 normal_a(0, 0, 0), normal_b(0, 0, 0);
          frontier.assign(1, p);
          visited.assign(1, p);
          add_oriented(normal_a, normals[p]);
          detail::walk_rings(
              frontier, next, parameters.rings, [&](Index u) { return one_rings[u]; },
              [&](Index q) {
                if (std::find(visited.begin(), visited.end(), q) != visited.end()) return false;
                visited.push_back(q);
                return true;
              },
              [&](Index q) {
                if (segment_of[q] == a) add_oriented(normal_a, normals[q]);
                else if (segment_of[q] == b) add_oriented(normal_b, normals[q]);
              });
          const float la = normal_a.norm(), lb = normal_b.norm();
          if (la == 0 || lb == 0) continue;
          if (std::abs((normal_a | normal_b) / (la * lb)) <= max_cos)
            peeled_here.push_back(p);
        }
      });
  const std::vector<Index> peeled = detail::concatenate(peeled_in_block);
  // Applied after the scan, so the test never sees a half-peeled boundary.
  for (Index p : peeled) {
    --segmentation.segment_size[segment_of[p]];
    segment_of[p] = static_cast<Index>(segmentation.segment_size.size());
    segmentation.segment_size.push_back(1);
  }
  // A narrow segment may have been peeled whole: renumber without the empty ones, keeping
  // the order of the others.
  std::vector<Index> new_id(segmentation.segment_size.size(), kNone);
  std::vector<Index> kept_size;
  for (std::size_t s = 0; s < new_id.size(); ++s)
    if (segmentation.segment_size[s] > 0) {
      new_id[s] = static_cast<Index>(kept_size.size());
      kept_size.push_back(segmentation.segment_size[s]);
    }
  for (Index& s : segment_of) s = new_id[s];
  segmentation.segment_size.swap(kept_size);
  return peeled.size();
}

}  // namespace featurelines
