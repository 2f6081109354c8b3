// No line edge across empty space (see empty_space.h).
#include "featurelines/empty_space.h"

#include "featurelines/errors.h"

#include "internal/block_gather.h"


#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace featurelines {

std::vector<double> segment_spacing(const std::vector<double>& point_spacing,
                                    const Segmentation& segmentation) {
  const std::size_t n = point_spacing.size();
  if (segmentation.segment_of_point.size() != n)
    throw InvalidInput("segment_spacing: one spacing and one segment per point are needed");
  std::vector<double> sum(segmentation.segment_count(), 0.0);
  std::vector<Index> count(segmentation.segment_count(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(point_spacing[i] > 0)) continue;
    const Index s = segmentation.segment_of_point[i];
    sum[s] += point_spacing[i];
    ++count[s];
  }
  for (std::size_t s = 0; s < sum.size(); ++s) sum[s] = count[s] ? sum[s] / count[s] : 0.0;
  return sum;
}

std::vector<double> segment_spacing(const std::vector<Vec3>& points, const IndexLists& one_rings,
                                    const Segmentation& segmentation) {
  if (one_rings.size() != points.size() || segmentation.segment_of_point.size() != points.size())
    throw InvalidInput("segment_spacing: one 1-ring and one segment per point are needed");
  return segment_spacing(point_spacing(points, one_rings), segmentation);
}

// The tree holds the points with a spacing (the outliers set aside have none).
struct SampledSpace::Tree {
  struct Adaptor {
    const std::vector<Vec3>& points;
    const std::vector<Index>& ids;
    std::size_t kdtree_get_point_count() const { return ids.size(); }
    float kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[ids[i]][dim]; }
    template <class BoundingBox>
    bool kdtree_get_bbox(BoundingBox&) const {
      return false;
    }
  };
  using Index3 = nanoflann::KDTreeSingleIndexAdaptor<
      nanoflann::L2_Simple_Adaptor<float, Adaptor, double>, Adaptor, 3, std::uint32_t>;

  std::vector<Index> ids;
  Adaptor adaptor;
  Index3 index;
  Tree(const std::vector<Vec3>& points, std::vector<Index> surface)
      : ids(std::move(surface)),
        adaptor{points, ids},
        index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    index.buildIndex();
  }
};

SampledSpace::SampledSpace(const std::vector<Vec3>& points,
                           const std::vector<double>& point_spacing,
                           const std::vector<Box>& boxes)
    : points_(points), spacing_(point_spacing) {
  if (point_spacing.size() != points.size())
    throw InvalidInput("SampledSpace: one spacing per point is needed");
  // A coarse grid of cells over the boxes' union marks where points are wanted.
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, widest = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const double l = std::min(boxes[i].a[d], boxes[i].b[d]) - boxes[i].margin;
      const double h = std::max(boxes[i].a[d], boxes[i].b[d]) + boxes[i].margin;
      lo[d] = i == 0 ? l : std::min(lo[d], l);
      hi[d] = i == 0 ? h : std::max(hi[d], h);
      widest = std::max(widest, boxes[i].margin);
    }
  std::vector<Index> surface;
  if (!boxes.empty()) {
    constexpr int kMaxCells = 128;
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double cell = std::max({widest, extent / kMaxCells, 1e-300});
    int dims[3];
    for (int d = 0; d < 3; ++d)
      dims[d] = std::min(kMaxCells, int((hi[d] - lo[d]) / cell) + 1);
    const auto cell_of = [&](double x, int d) {
      return std::min(dims[d] - 1, std::max(0, int((x - lo[d]) / cell)));
    };
    std::vector<char> marked(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], 0);
    std::vector<char> marked_x(static_cast<std::size_t>(dims[0]), 0);  // a marked cell in the slab
    for (const Box& box : boxes) {
      int from[3], to[3];
      for (int d = 0; d < 3; ++d) {
        from[d] = cell_of(std::min(box.a[d], box.b[d]) - box.margin, d);
        to[d] = cell_of(std::max(box.a[d], box.b[d]) + box.margin, d);
      }
      for (int x = from[0]; x <= to[0]; ++x) {
        marked_x[std::size_t(x)] = 1;
        for (int y = from[1]; y <= to[1]; ++y)
          for (int z = from[2]; z <= to[2]; ++z)
            marked[(std::size_t(x) * dims[1] + y) * dims[2] + z] = 1;
      }
    }
    // Every point is looked at (three times a run): in parallel, gathered in index order.
    std::vector<std::vector<Index>> blocks = detail::gather_per_block<Index>(
        points.size(), [&](std::size_t first, std::size_t last, std::vector<Index>& out) {
          for (std::size_t i = first; i < last; ++i) {
            const Vec3& p = points[i];
            if (p[0] < lo[0] || p[0] > hi[0] || p[1] < lo[1] || p[1] > hi[1] ||
                p[2] < lo[2] || p[2] > hi[2] || !(point_spacing[i] > 0))
              continue;
            const int x = cell_of(p[0], 0);
            if (!marked_x[std::size_t(x)]) continue;  // one division for most points
            if (marked[(std::size_t(x) * dims[1] + cell_of(p[1], 1)) * dims[2] + cell_of(p[2], 2)])
              out.push_back(Index(i));
          }
        });
    surface = detail::concatenate(blocks);
  }
  tree_ = std::make_unique<Tree>(points, std::move(surface));
}

SampledSpace::~SampledSpace() = default;

bool SampledSpace::within(const Vec3& q, double spacings, double reach) const {
  const float query[3] = {q[0], q[1], q[2]};
  std::uint32_t nearest = 0;
  double d2 = 0;
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&nearest, &d2);
  tree_->index.findNeighbors(result, query, nanoflann::SearchParams());
  const double limit = std::max(reach, spacings * spacing_[tree_->ids[nearest]]);
  return d2 <= limit * limit;
}

bool SampledSpace::point_is_sampled(const Vec3& q, double spacings) const {
  return !tree_->ids.empty() && within(q, spacings, 0.0);
}

bool SampledSpace::segment_is_sampled(const Vec3& a, const Vec3& b, double step,
                                      double reach) const {
  if (tree_->ids.empty()) return false;
  const double length = (b - a).norm();
  const int probes = std::max(1, int(std::ceil(length / std::max(step, 1e-300))));
  for (int s = 0; s <= probes; ++s) {
    const float t = float(s) / float(probes);
    if (!within(a + (b - a) * t, 2.0, reach)) return false;
  }
  return true;
}

namespace {

double local_spacing(const FeatureGraph& graph, const std::vector<double>& spacing, Index v) {
  if (v < spacing.size()) return spacing[v];
  double s = 0;
  for (Index w : graph.neighbors(v))
    if (w < spacing.size()) s = std::max(s, spacing[w]);
  return s;
}

}  // namespace

std::size_t cut_edges_across_empty_space(FeatureGraph& graph, const std::vector<Vec3>& points,
                                         const std::vector<double>& point_spacing,
                                         const std::vector<double>& segment_spacing,
                                         const LongEdgeParameters& parameters) {
  if (!(parameters.factor > 0)) return 0;
  // The graph's own vector: indexing it stays valid when a split appends a slot.
  const std::vector<Vec3>& positions = graph.positions();
  // An edge to probe: the probe step, the reach of its ends, whether it is long enough
  // to be split.
  struct Candidate {
    Edge edge;
    double local, reach;
    bool long_edge;
  };
  std::vector<Candidate> candidates;
  std::vector<Edge> cut, split;
  std::vector<double> split_local;
  std::vector<SampledSpace::Box> boxes;
  for (const Edge& e : graph.edges()) {
    // The finer end decides, with a margin of 2: the 1-ring spacing of a segment averages
    // its points' and exceeds the spacing by area where the points line up along scan
    // lines (measured on the real scans against bench/degrade.cpp's r_8 sqrt(pi / 8)).
    const double sa = local_spacing(graph, segment_spacing, e.first);
    const double sb = local_spacing(graph, segment_spacing, e.second);
    const double finer = std::min(sa, sb) > 0 ? std::min(sa, sb) : std::max(sa, sb);
    const double local = 0.5 * finer;
    const Vec3& a = positions[e.first];
    const Vec3& b = positions[e.second];
    // A segment's vertex is on the data (its representative point, or moved onto the
    // crease within reach of its points); a vertex that is no segment (a corner made by
    // close_gaps where two rays meet) may lie off it, so its edges are probed whatever
    // their length.
    const bool ends_on_data =
        e.first < segment_spacing.size() && e.second < segment_spacing.size();
    const bool long_edge = (a - b).norm() > parameters.factor * local;
    if (!(local > 0) || (ends_on_data && !long_edge)) continue;
    if (parameters.remove_beyond > 0 &&
        (a - b).norm() > parameters.remove_beyond * std::max(sa, sb)) {
      cut.push_back(e);
      continue;
    }
    // Empty space is a gap wider than about `factor` spacings of the coarser end: between
    // scan stripes (gaps of 2-3 spacings) a crease runs on.
    const double reach = ends_on_data ? 0.5 * parameters.factor * std::max(sa, sb) : 0.0;
    if (ends_on_data && (a - b).norm() <= 2 * reach) {
      // Every probe lies within `reach` of an end, which is on the data: no need to look.
      if (parameters.split_sampled) {
        split.push_back(e);
        split_local.push_back(local);
      }
      continue;
    }
    candidates.push_back({e, local, reach, long_edge});
    // The probes reach twice a point's spacing; a point 8 local spacings off is no help.
    boxes.push_back({a, b, 8 * std::max(sa, sb)});
  }
  if (!candidates.empty()) {
    const SampledSpace space(points, point_spacing, boxes);
    for (const Candidate& c : candidates) {
      const Edge& e = c.edge;
      bool corner_off = false;
      for (Index v : {e.first, e.second})
        corner_off = corner_off || (v >= segment_spacing.size() &&
                                    !space.point_is_sampled(positions[v],
                                                            parameters.corner_within_spacings));
      if (!corner_off &&
          space.segment_is_sampled(positions[e.first], positions[e.second], c.local, c.reach)) {
        if (parameters.split_sampled && c.long_edge) {
          split.push_back(e);
          split_local.push_back(c.local);
        }
      } else {
        cut.push_back(e);
      }
    }
  }
  for (const Edge& e : cut) graph.remove_edge(e.first, e.second);
  for (std::size_t i = 0; i < split.size(); ++i) {
    const Edge& e = split[i];
    const Vec3 a = positions[e.first], b = positions[e.second];
    const int pieces = int(std::ceil((a - b).norm() / (parameters.factor * split_local[i])));
    graph.remove_edge(e.first, e.second);
    Index previous = e.first;
    for (int p = 1; p < pieces; ++p) {
      const Index v = graph.add_slot(a + (b - a) * (float(p) / float(pieces)));
      graph.add_edge(previous, v);
      previous = v;
    }
    graph.add_edge(previous, e.second);
  }
  return cut.size();
}

}  // namespace featurelines
