// Scoring lines against true sharp curves. Distances are exact point-to-segment distances,
// found through a k-d tree on the midpoints of short pieces of the segments.
#include "featurelines/tools/evaluation.h"

#include "featurelines/errors.h"
#include "vec3d.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace featurelines::tools {
namespace {

/// A weighted sample of a set of segments: its position and the length it stands for.
struct Sample {
  Vec3d p;
  double weight;
};

/// Splits a segment into ceil(len / step) equal pieces and calls f(a, b, piece_index, n).
template <class F>
void split(const Vec3d& a, const Vec3d& b, double step, F&& f) {
  const double len = norm(sub(b, a));
  const std::size_t n =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / step)));
  for (std::size_t i = 0; i < n; ++i)
    f(lerp(a, b, double(i) / double(n)), lerp(a, b, double(i + 1) / double(n)), i, n);
}

/// Piece midpoints at spacing <= step, each weighted by its piece's length.
std::vector<Sample> sample_segments(const std::vector<std::pair<Vec3d, Vec3d>>& segments,
                                    double step) {
  std::vector<Sample> samples;
  for (const auto& s : segments)
    split(s.first, s.second, step, [&](const Vec3d& a, const Vec3d& b, std::size_t, std::size_t) {
      samples.push_back({lerp(a, b, 0.5), norm(sub(b, a))});
    });
  return samples;
}

/// Closest-point queries on a set of segments. Each segment is cut into pieces of length
/// <= max_piece; the tree holds piece midpoints. A piece whose midpoint is at distance m is
/// at distance >= m - max_piece/2, which bounds the radius search that makes it exact.
class SegmentIndex {
 public:
  struct Nearest {
    double distance = std::numeric_limits<double>::infinity();
    std::size_t segment = 0;
    double t = 0;  ///< position of the closest point on that segment, in [0, 1]
  };

  SegmentIndex(std::vector<std::pair<Vec3d, Vec3d>> segments, double max_piece)
      : segments_(std::move(segments)) {
    for (std::size_t s = 0; s < segments_.size(); ++s)
      split(segments_[s].first, segments_[s].second, max_piece,
            [&](const Vec3d& a, const Vec3d& b, std::size_t, std::size_t) {
              pieces_.push_back({a, b, s});
              half_piece_ = std::max(half_piece_, 0.5 * norm(sub(b, a)));
            });
    adaptor_.pieces = &pieces_;
    tree_ = std::make_unique<Tree>(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    if (!pieces_.empty()) tree_->buildIndex();
  }

  // The tree refers to adaptor_, so the index stays where it was built.
  SegmentIndex(const SegmentIndex&) = delete;
  SegmentIndex& operator=(const SegmentIndex&) = delete;

  /// Whether some segment passes within r of p.
  bool within(const Vec3d& p, double r, std::vector<std::pair<std::size_t, double>>& scratch) const {
    if (pieces_.empty()) return false;
    std::size_t index;
    double d2;
    const double q[3] = {p.x, p.y, p.z};
    tree_->knnSearch(q, 1, &index, &d2);
    if (std::sqrt(d2) <= r) return true;  // the piece is at most as far as its midpoint
    const double reach = r + half_piece_;
    scratch.clear();
    tree_->radiusSearch(q, reach * reach, scratch, nanoflann::SearchParams(32, 0, false));
    for (const auto& m : scratch)
      if (piece_distance(m.first, p).first <= r) return true;
    return false;
  }

  Nearest nearest(const Vec3d& p, std::vector<std::pair<std::size_t, double>>& scratch) const {
    Nearest best;
    if (pieces_.empty()) return best;
    std::size_t index;
    double d2;
    const double q[3] = {p.x, p.y, p.z};
    tree_->knnSearch(q, 1, &index, &d2);
    const double reach = std::sqrt(d2) + half_piece_;
    scratch.clear();
    tree_->radiusSearch(q, reach * reach * (1 + 1e-12) + 1e-300, scratch,
                        nanoflann::SearchParams(32, 0, false));
    if (scratch.empty()) scratch.push_back({index, d2});
    // Smallest piece index first among ties, so the answer does not depend on the tree.
    std::sort(scratch.begin(), scratch.end());
    for (const auto& m : scratch) {
      const auto [d, t] = piece_distance(m.first, p);
      if (d < best.distance) {
        const Piece& piece = pieces_[m.first];
        const auto& seg = segments_[piece.segment];
        const double seg_len = norm(sub(seg.second, seg.first));
        const double along = norm(sub(lerp(piece.a, piece.b, t), seg.first));
        best = {d, piece.segment, seg_len > 0 ? along / seg_len : 0.0};
      }
    }
    return best;
  }

 private:
  struct Piece {
    Vec3d a, b;
    std::size_t segment;
  };
  struct Adaptor {
    const std::vector<Piece>* pieces = nullptr;
    std::size_t kdtree_get_point_count() const { return pieces->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const {
      const Piece& p = (*pieces)[i];
      const double a = dim == 0 ? p.a.x : dim == 1 ? p.a.y : p.a.z;
      const double b = dim == 0 ? p.b.x : dim == 1 ? p.b.y : p.b.z;
      return 0.5 * (a + b);
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>,
                                                   Adaptor, 3, std::size_t>;

  /// Distance from p to a piece and the position of the closest point on it.
  std::pair<double, double> piece_distance(std::size_t i, const Vec3d& p) const {
    const Piece& piece = pieces_[i];
    const Vec3d d = sub(piece.b, piece.a);
    const double dd = dot(d, d);
    const double t = dd > 0 ? std::clamp(dot(sub(p, piece.a), d) / dd, 0.0, 1.0) : 0.0;
    return {norm(sub(p, lerp(piece.a, piece.b, t))), t};
  }

  std::vector<std::pair<Vec3d, Vec3d>> segments_;
  std::vector<Piece> pieces_;
  double half_piece_ = 0;
  Adaptor adaptor_;
  std::unique_ptr<Tree> tree_;
};

std::vector<std::pair<Vec3d, Vec3d>> to_pairs(const std::vector<LineSegment>& segments) {
  std::vector<std::pair<Vec3d, Vec3d>> pairs;
  pairs.reserve(segments.size());
  for (const auto& s : segments) pairs.emplace_back(to_d(s.a), to_d(s.b));
  return pairs;
}

std::vector<std::pair<Vec3d, Vec3d>> edges_of(const LineMesh& lines) {
  std::vector<std::pair<Vec3d, Vec3d>> pairs;
  pairs.reserve(lines.n_edges());
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    pairs.emplace_back(to_d(lines.point(lines.from_vertex_handle(h))),
                       to_d(lines.point(lines.to_vertex_handle(h))));
  }
  return pairs;
}

void check_tau(double tau) {
  if (!(tau > 0) || !std::isfinite(tau))
    throw InvalidInput("scoring: the tolerance tau must be a positive finite number.");
}

/// Share of the samples' weight within tau of the index.
double covered_share(const std::vector<Sample>& samples, const SegmentIndex& index,
                     double tau) {
  double total = 0, covered = 0;
  std::vector<std::pair<std::size_t, double>> scratch;
  for (const Sample& s : samples) {
    total += s.weight;
    if (index.within(s.p, tau, scratch)) covered += s.weight;
  }
  return total > 0 ? covered / total : 0.0;
}

double f1_of(double p, double r) { return p + r > 0 ? 2 * p * r / (p + r) : 0.0; }

struct UnionFind {
  std::vector<Index> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

Score score_lines(const LineMesh& lines, const std::vector<LineSegment>& truth, double tau) {
  check_tau(tau);
  const double step = tau / 10;
  const auto output = edges_of(lines);
  const SegmentIndex truth_index(to_pairs(truth), step);
  const SegmentIndex output_index(output, step);

  Score score;
  score.precision = covered_share(sample_segments(output, step), truth_index, tau);
  score.recall = covered_share(sample_segments(to_pairs(truth), step), output_index, tau);
  score.f1 = f1_of(score.precision, score.recall);

  std::vector<std::size_t> degree(lines.n_vertices(), 0);
  UnionFind components(lines.n_vertices());
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    const auto a = static_cast<Index>(lines.from_vertex_handle(h).idx());
    const auto b = static_cast<Index>(lines.to_vertex_handle(h).idx());
    ++degree[a];
    ++degree[b];
    components.unite(a, b);
  }
  for (std::size_t v = 0; v < degree.size(); ++v) {
    if (degree[v] == 1) ++score.open_ends;
    if (degree[v] >= 3) ++score.junctions;
    if (degree[v] > 0 && components.find(static_cast<Index>(v)) == v) ++score.components;
  }
  return score;
}

Score score_points(const std::vector<Vec3>& flagged, const std::vector<LineSegment>& truth,
                   double tau) {
  check_tau(tau);
  const double step = tau / 10;
  const SegmentIndex truth_index(to_pairs(truth), step);
  // The flagged points as zero-length segments, so the same exact index serves recall.
  std::vector<std::pair<Vec3d, Vec3d>> points;
  points.reserve(flagged.size());
  for (const Vec3& p : flagged) points.emplace_back(to_d(p), to_d(p));
  const SegmentIndex point_index(points, step);

  Score score;
  std::size_t near = 0;
  std::vector<std::pair<std::size_t, double>> scratch;
  for (const auto& p : points)
    if (truth_index.within(p.first, tau, scratch)) ++near;
  score.precision = flagged.empty() ? 0.0 : double(near) / double(flagged.size());
  score.recall = covered_share(sample_segments(to_pairs(truth), step), point_index, tau);
  score.f1 = f1_of(score.precision, score.recall);
  return score;
}

double max_vertex_distance(const LineMesh& lines, const std::vector<LineSegment>& truth) {
  if (lines.n_vertices() == 0) return 0;
  if (truth.empty()) return std::numeric_limits<double>::infinity();
  // Pieces of 1/1000 of the truth's extent keep each radius search small.
  std::vector<Vec3> ends;
  for (const auto& s : truth) {
    ends.push_back(s.a);
    ends.push_back(s.b);
  }
  double extent = bounding_box_diagonal(ends);
  if (!(extent > 0)) extent = 1;
  const SegmentIndex index(to_pairs(truth), extent / 1000);
  double worst = 0;
  std::vector<std::pair<std::size_t, double>> scratch;
  for (auto v : lines.vertices())
    worst = std::max(worst, index.nearest(to_d(lines.point(v)), scratch).distance);
  return worst;
}

// The test for one closed curve C of length L (step s = tau/10):
//  1. every sample of C (piece midpoints at spacing <= s) is within tau of an output edge;
//  2. let E' be the output edges all of whose samples (both ends and the midpoints of pieces
//     of length <= s) are within tau of C. Each vertex v of E' gets the arc-length position
//     t(v) in [0, L) of its closest point on C; an edge (a, b) advances by
//     d(a, b) = t(b) - t(a) wrapped into (-L/2, L/2]. C is recovered when E' has a cycle
//     whose advances sum to a non-zero multiple of L, i.e. a cycle that runs around C.
//     Such a cycle exists iff some non-tree edge of a spanning forest of E' (potentials
//     summed along tree edges) closes with a mismatch of about L: the fundamental cycles
//     generate all cycles, and their windings add.
std::size_t closed_loops_recovered(const LineMesh& lines,
                                   const std::vector<std::vector<Vec3>>& closed_curves,
                                   double tau) {
  check_tau(tau);
  const double step = tau / 10;
  const auto output = edges_of(lines);
  const SegmentIndex output_index(output, step);
  std::vector<std::pair<std::size_t, double>> scratch;
  std::size_t recovered = 0;

  for (const auto& curve : closed_curves) {
    if (curve.size() < 3 || !(curve.front() == curve.back())) continue;  // not closed
    std::vector<std::pair<Vec3d, Vec3d>> pieces;
    std::vector<double> start;  // arc length at the start of each curve segment
    double total = 0;
    for (std::size_t i = 1; i < curve.size(); ++i) {
      pieces.emplace_back(to_d(curve[i - 1]), to_d(curve[i]));
      start.push_back(total);
      total += norm(sub(pieces.back().second, pieces.back().first));
    }
    if (!(total > 0)) continue;

    // Condition 1.
    bool covered = true;
    for (const Sample& s : sample_segments(pieces, step))
      if (!output_index.within(s.p, tau, scratch)) {
        covered = false;
        break;
      }
    if (!covered) continue;

    // Condition 2: the near edges, and each of their vertices' positions along C.
    const SegmentIndex curve_index(pieces, step);
    const auto n = lines.n_vertices();
    std::vector<double> position(n, -1);  // -1: not yet computed
    auto position_of = [&](Index v) {
      if (position[v] < 0) {
        const auto near = curve_index.nearest(to_d(lines.point(LineMesh::VertexHandle(int(v)))),
                                              scratch);
        const auto& seg = pieces[near.segment];
        position[v] = start[near.segment] + near.t * norm(sub(seg.second, seg.first));
      }
      return position[v];
    };
    std::vector<std::vector<std::pair<Index, double>>> adjacent(n);  // (other end, advance)
    for (auto e : lines.edges()) {
      const auto h = lines.halfedge_handle(e, 0);
      const auto a = static_cast<Index>(lines.from_vertex_handle(h).idx());
      const auto b = static_cast<Index>(lines.to_vertex_handle(h).idx());
      const Vec3d pa = to_d(lines.point(lines.from_vertex_handle(h)));
      const Vec3d pb = to_d(lines.point(lines.to_vertex_handle(h)));
      bool near = curve_index.within(pa, tau, scratch) && curve_index.within(pb, tau, scratch);
      if (near)
        split(pa, pb, step, [&](const Vec3d& x, const Vec3d& y, std::size_t, std::size_t) {
          near = near && curve_index.within(lerp(x, y, 0.5), tau, scratch);
        });
      if (!near) continue;
      double advance = position_of(b) - position_of(a);
      if (advance > total / 2) advance -= total;
      if (advance <= -total / 2) advance += total;
      adjacent[a].push_back({b, advance});
      adjacent[b].push_back({a, -advance});
    }

    // Spanning forest by depth-first search; a non-tree edge closing with a mismatch of
    // more than L/2 closes a cycle around C. Tree edges are skipped by their parent link.
    std::vector<double> potential(n, 0);
    std::vector<char> seen(n, 0);
    std::vector<Index> parent(n, std::numeric_limits<Index>::max());
    std::vector<Index> stack;
    bool winds = false;
    for (Index root = 0; root < n && !winds; ++root) {
      if (seen[root] || adjacent[root].empty()) continue;
      seen[root] = 1;
      stack.push_back(root);
      while (!stack.empty() && !winds) {
        const Index v = stack.back();
        stack.pop_back();
        bool parent_edge_skipped = false;
        for (const auto& [w, advance] : adjacent[v]) {
          if (w == parent[v] && !parent_edge_skipped) {
            parent_edge_skipped = true;  // the tree edge itself (once: a parallel edge counts)
            continue;
          }
          if (!seen[w]) {
            seen[w] = 1;
            parent[w] = v;
            potential[w] = potential[v] + advance;
            stack.push_back(w);
          } else if (std::abs(potential[v] + advance - potential[w]) > total / 2) {
            winds = true;
            break;
          }
        }
      }
      stack.clear();
    }
    if (winds) ++recovered;
  }
  return recovered;
}

}  // namespace featurelines::tools
