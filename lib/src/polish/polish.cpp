// Step 7 (ours, not in the paper): the polishing of G_clean, and its graph items.
#include "featurelines/polish.h"

#include "featurelines/close_gaps.h"
#include "featurelines/data_borders.h"
#include "featurelines/empty_space.h"
#include "featurelines/refine_vertices.h"

#include "graph_walks.h"

#include "internal/geometry.h"
#include "internal/local_pca.h"
#include "internal/rings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace featurelines {

FeatureGraph break_short_cycles(FeatureGraph graph, int max_cycle_edges) {
  if (max_cycle_edges < 3) return graph;
  // Only edges are removed below, so the positions stay where they are.
  const std::vector<Vec3>& positions = graph.positions();
  std::vector<Edge> edges = graph.edges();
  std::vector<double> length(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
    length[i] = (positions[edges[i].first] - positions[edges[i].second]).norm();
  std::vector<std::size_t> order(edges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });

  // The shortest detour a -> b of at most `hops` edges avoiding the edge (a, b), as the
  // cycle it closes (empty if none).
  constexpr Index kNone = ~Index(0);
  std::vector<Index> seen(graph.slot_count(), kNone), parent(graph.slot_count(), kNone);
  std::vector<Index> frontier, next, cycle;
  auto detour_cycle = [&](Index a, Index b, int hops, Index stamp) {
    cycle.clear();
    frontier.assign(1, a);
    seen[a] = stamp;
    for (int h = 0; h < hops && cycle.empty(); ++h)
      detail::next_ring(
          frontier, next, [&](Index v) -> const std::vector<Index>& { return graph.neighbors(v); },
          [&](Index v, Index u) {
            // The first way to b found ends the search (the rest of its ring joins nothing).
            if (!cycle.empty() || (v == a && u == b)) return false;
            if (u == b) {
              for (Index w = v; w != a; w = parent[w]) cycle.push_back(w);
              cycle.push_back(a);
              cycle.push_back(b);
              return false;
            }
            if (seen[u] == stamp) return false;
            seen[u] = stamp;
            parent[u] = v;
            return true;
          });
  };
  // Isoperimetric quotient 4 pi area / perimeter^2: 1 for a circle, near 0 for a cycle
  // whose two sides run along the same crease.
  auto roundness = [&](const std::vector<Index>& c) {
    Vec3 area(0, 0, 0);
    double perimeter = 0;
    const Vec3& origin = positions[c[0]];
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Vec3& p = positions[c[i]];
      const Vec3& q = positions[c[(i + 1) % c.size()]];
      area += ((p - origin) % (q - origin)) * 0.5f;
      perimeter += (q - p).norm();
    }
    return perimeter > 0 ? 4 * detail::kPi * area.norm() / (perimeter * perimeter) : 0.0;
  };
  Index stamp = 0;
  for (std::size_t i : order) {
    const auto [a, b] = edges[i];
    detour_cycle(a, b, max_cycle_edges - 1, stamp++);
    if (cycle.empty()) continue;
    if (cycle.size() <= 4 || roundness(cycle) < 0.1) graph.remove_edge(a, b);
  }
  return graph;
}

FeatureGraph merge_close_vertices(FeatureGraph graph, double radius) {
  if (!(radius > 0)) return graph;
  const std::vector<Vec3>& positions = graph.positions();
  const std::vector<Index> vertices = graph.vertices();
  // Vertices sorted by x: a cluster's candidates are in the slab |x - x_v| <= radius.
  std::vector<Index> by_x = vertices;
  std::sort(by_x.begin(), by_x.end(), [&](Index a, Index b) {
    return std::make_pair(positions[a][0], a) < std::make_pair(positions[b][0], b);
  });
  constexpr Index kNone = ~Index(0);
  std::vector<Index> cluster(graph.slot_count(), kNone);
  // The means are written after the search, which must see the positions it sorted by.
  std::vector<std::pair<Index, Vec3>> means;
  const double r2 = radius * radius;
  for (Index v : vertices) {
    if (cluster[v] != kNone) continue;
    cluster[v] = v;
    const Vec3 centre = positions[v];
    auto it = std::lower_bound(by_x.begin(), by_x.end(), centre[0] - radius,
                               [&](Index u, double x) { return positions[u][0] < x; });
    Vec3 sum = centre;
    int count = 1;
    for (; it != by_x.end() && positions[*it][0] <= centre[0] + radius; ++it)
      if (cluster[*it] == kNone && (positions[*it] - centre).sqrnorm() <= r2) {
        cluster[*it] = v;
        sum += positions[*it];
        ++count;
      }
    means.emplace_back(v, sum / float(count));
  }
  for (const auto& [v, mean] : means) graph.set_position(v, mean);
  FeatureGraph merged(graph.positions());
  for (Index v : vertices) merged.add_vertex(cluster[v]);
  for (const Edge& e : graph.edges()) {
    const Index a = cluster[e.first], b = cluster[e.second];
    if (a != b) merged.add_edge(a, b);
  }
  return merged;
}

FeatureGraph remove_spikes_at_junctions(FeatureGraph graph, double max_angle_degrees) {
  if (!(max_angle_degrees > 0)) return graph;
  // Vertices and edges change below, never the positions.
  const std::vector<Vec3>& positions = graph.positions();
  const double min_cos = std::cos(detail::radians(max_angle_degrees));
  // Within two edges of a junction: the spike's neighbour may itself be a spike's leftover.
  auto near_junction = [&](Index v) {
    for (Index u : graph.neighbors(v)) {
      if (graph.degree(u) >= 3) return true;
      for (Index w : graph.neighbors(u))
        if (w != v && graph.degree(w) >= 3) return true;
    }
    return false;
  };
  // Passes in index order until none removes a vertex: removing one can make its
  // neighbour a spike.
  for (bool removed = true; removed;) {
    removed = false;
    for (Index v : graph.vertices()) {
      if (graph.degree(v) != 2 || !near_junction(v)) continue;
      const Index u = graph.neighbors(v)[0], w = graph.neighbors(v)[1];
      const Vec3 a = positions[u] - positions[v], b = positions[w] - positions[v];
      const double la = a.norm(), lb = b.norm();
      if (!(la > 0 && lb > 0)) continue;
      if ((a | b) / (la * lb) <= min_cos) continue;  // a wide angle: the line goes on
      graph.remove_vertex(v);
      if (!graph.has_edge(u, w)) graph.add_edge(u, w);
      removed = true;
    }
  }
  return graph;
}

FeatureGraph place_junctions_at_corners(FeatureGraph graph, double max_shift,
                                        double line_tolerance, std::size_t* moved) {
  if (moved) *moved = 0;
  if (!(max_shift > 0)) return graph;
  // A chain's line is fitted to its vertices 2 to 6 from the junction: the first one is
  // often bent towards where the junction was attached.
  constexpr int kChainVertices = 6;
  // The lines must fix a point at least as well as two lines 30 degrees apart do: the
  // smallest eigenvalue of sum(I - d d^T) is then 1 - cos 30.
  constexpr double kMinDetermination = 0.134;
  const std::vector<Vec3>& positions = graph.positions();
  const auto vec = [&](Index v) {
    return Eigen::Vector3d(positions[v][0], positions[v][1], positions[v][2]);
  };
  // Decided on the positions as they are, then moved: the junctions' order does not matter.
  std::vector<std::pair<Index, Vec3>> moves;
  std::vector<Eigen::Vector3d> chain;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> lines;  // (centre, direction)
  for (Index j : graph.vertices()) {
    if (graph.degree(j) < 3) continue;
    Eigen::Matrix3d normal_equations = Eigen::Matrix3d::Zero();
    Eigen::Vector3d right_side = Eigen::Vector3d::Zero();
    lines.clear();
    for (Index first : graph.neighbors(j)) {
      chain.clear();
      Index previous = j, current = first;
      for (int step = 1; step <= kChainVertices && current != j; ++step) {
        if (step >= 2) chain.push_back(vec(current));
        if (graph.degree(current) != 2) break;
        const Index next = detail::next_along_chain(graph, previous, current);
        previous = current;
        current = next;
      }
      if (chain.size() < 3) continue;  // two points are always "straight"
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& x : chain) centre += x;
      centre /= double(chain.size());
      Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
      for (const auto& x : chain) spread += (x - centre) * (x - centre).transpose();
      const detail::PrincipalAxes axes = detail::principal_axes(spread);
      // A chain of (nearly) coincident vertices has no direction.
      if (!(axes.eigenvalue[2] > double(chain.size()) * line_tolerance * line_tolerance)) continue;
      const Eigen::Vector3d d = axes.axis[2].normalized();
      const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - d * d.transpose();
      double off = 0;
      for (const auto& x : chain) off = std::max(off, (across * (x - centre)).norm());
      if (off > line_tolerance) continue;  // a bent chain (a curve, or noise): no line
      normal_equations += across;
      right_side += across * centre;
      lines.emplace_back(centre, d);
    }
    if (lines.size() < 2) continue;
    if (!(detail::principal_axes(normal_equations).eigenvalue[0] >= kMinDetermination)) continue;
    // The point nearest to the lines (least squares); they must meet there.
    const Eigen::Vector3d x = normal_equations.ldlt().solve(right_side);
    bool meet = true;
    for (const auto& [centre, d] : lines) {
      const Eigen::Vector3d r = x - centre;
      meet = meet && (r - d * d.dot(r)).norm() <= line_tolerance;
    }
    const Vec3 corner = Vec3(float(x[0]), float(x[1]), float(x[2]));
    if (meet && (corner - positions[j]).norm() <= max_shift) moves.emplace_back(j, corner);
  }
  for (const auto& [j, corner] : moves) graph.set_position(j, corner);
  if (moved) *moved = moves.size();
  return graph;
}

FeatureGraph join_ends_to_nearby_vertices(FeatureGraph graph, double radius, int min_hops,
                                          std::size_t* joined) {
  if (joined) *joined = 0;
  if (!(radius > 0)) return graph;
  // Vertices and edges change below, never the positions.
  const std::vector<Vec3>& positions = graph.positions();
  // Vertices sorted by x: an end's candidates are in the slab |x - x_end| <= radius.
  // (Non-finite positions are no candidates; the pipeline never makes them.)
  std::vector<Index> by_x;
  for (Index v : graph.vertices())
    if (std::isfinite(positions[v][0]) && std::isfinite(positions[v][1]) &&
        std::isfinite(positions[v][2]))
      by_x.push_back(v);
  std::sort(by_x.begin(), by_x.end(), [&](Index a, Index b) {
    return std::make_pair(positions[a][0], a) < std::make_pair(positions[b][0], b);
  });
  constexpr Index kNone = ~Index(0);
  std::vector<Index> own_line(graph.slot_count(), kNone), frontier, next;
  const double r2 = radius * radius;
  // The ends as they are: a vertex that becomes an end here (an isolated target) is not
  // taken on, so joins never chain.
  std::vector<Index> ends;
  for (Index v : graph.vertices())
    if (graph.degree(v) == 1) ends.push_back(v);
  for (Index e : ends) {
    // An end removed by a join is gone; one joined to is no end any more.
    if (!graph.has_vertex(e) || graph.degree(e) != 1) continue;
    // The vertices within min_hops edges of the end (at least 2: its neighbour and the
    // neighbour's, to which a join would only shorten the line): a join there would close
    // a small loop.
    detail::mark_within_edges(graph, e, std::max(min_hops, 2), own_line, e, frontier, next);
    const Vec3& x = positions[e];
    Index target = kNone;
    double nearest = r2;
    auto it = std::lower_bound(by_x.begin(), by_x.end(), x[0] - radius,
                               [&](Index u, double value) { return positions[u][0] < value; });
    for (; it != by_x.end() && positions[*it][0] <= x[0] + radius; ++it) {
      const Index t = *it;
      if (own_line[t] == e || !graph.has_vertex(t)) continue;
      const double d2 = (positions[t] - x).sqrnorm();
      if (d2 <= nearest) {  // ties: the later in x order (the sort is total)
        nearest = d2;
        target = t;
      }
    }
    if (target == kNone) continue;
    // Nothing moves, and no new edge is longer than the end's own edge (which the length
    // checks of empty_space.h passed at the end's spacing; a bound, not their test):
    // where the target is no farther from the end's neighbour than the end, the end goes
    // and its line runs on into the target (an end beside the other line, or one that
    // overshot it, is trimmed back to it); where it is within that length of the end, the
    // end is joined to it; else the end stays open.
    const Index n = graph.neighbors(e)[0];
    const double end_edge = (positions[e] - positions[n]).norm();
    if ((positions[target] - positions[n]).norm() <= end_edge) {
      graph.remove_vertex(e);
      graph.add_edge(n, target);
    } else if ((positions[target] - positions[e]).norm() <= end_edge) {
      graph.add_edge(e, target);
    } else {
      continue;
    }
    if (joined) ++*joined;
  }
  return graph;
}

FeatureGraph slide_junctions_to_corners(FeatureGraph graph) {
  // Only edges change below, never the positions.
  const std::vector<Vec3>& positions = graph.positions();
  auto distance = [&](Index a, Index b) { return (positions[a] - positions[b]).norm(); };
  auto direction_cos = [&](Index j, Index a, Index b) {
    const Vec3 u = positions[a] - positions[j], w = positions[b] - positions[j];
    const double lu = u.norm(), lw = w.norm();
    return lu > 0 && lw > 0 ? double(u | w) / (lu * lw) : 1.0;
  };
  // Junctions to look at, in index order; a junction a chain slid to is looked at next.
  std::vector<Index> pending;
  for (Index v : graph.vertices())
    if (graph.degree(v) == 3) pending.push_back(v);
  std::reverse(pending.begin(), pending.end());  // popped from the back: index order
  while (!pending.empty()) {
    const Index j = pending.back();
    pending.pop_back();
    if (graph.degree(j) != 3) continue;
    const std::vector<Index> nb = graph.neighbors(j);
    // The through pair: the two neighbours whose directions are most opposite.
    int attached = 0;
    double most_opposite = 2;
    for (int i = 0; i < 3; ++i) {
      const double c = direction_cos(j, nb[(i + 1) % 3], nb[(i + 2) % 3]);
      if (c < most_opposite) {
        most_opposite = c;
        attached = i;
      }
    }
    const Index a = nb[attached];
    const Index b1 = nb[(attached + 1) % 3], b2 = nb[(attached + 2) % 3];
    const Index b = distance(a, b1) <= distance(a, b2) ? b1 : b2;
    if (!(distance(a, b) < distance(a, j)) || graph.has_edge(a, b)) continue;
    graph.remove_edge(a, j);
    graph.add_edge(a, b);
    pending.push_back(b);
  }
  return graph;
}

FeatureGraph polish(FeatureGraph graph, const PolishContext& context,
                    const PolishParameters& parameters, PolishReport& report) {
  const CleanUpParameters& cleaning = context.clean_up;
  LongEdgeParameters long_edges;
  long_edges.factor = parameters.max_edge_spacings;
  auto cut_long_edges = [&](const LongEdgeParameters& options) {
    return cut_edges_across_empty_space(graph, context.points, context.point_spacing,
                                        context.segment_spacing, options);
  };
  // Move the vertices onto the crease, merge the parallel chains this makes coincide, break
  // the thin cycles they leave, close the remaining gaps by direction, clean up, join the
  // chains at the corners where three creases meet (and place their junctions there), and
  // clean up again.
  RefinementParameters refinement;
  refinement.min_crease_angle_degrees = context.min_crease_angle_degrees;
  refinement.two_scale_crease_test = parameters.two_scale_crease_test;
  refinement.crease_test = context.crease_test;
  // Measured (bench/README.md, issue 11): where the normals are 1-ring or k-nearest the
  // two-scale angle alone decides on a clear crease; with wider normals (the noisiest
  // clouds) the planes' check of refine_vertices stays for every vertex.
  refinement.crease_test_decides = context.crease_test_decides;
  refine_vertices(graph, context.points, context.step1, context.g_all, refinement,
                  &report.crease_angles);
  const double merge_radius = parameters.merge_radius_factor * median_edge_length(graph);
  graph = merge_close_vertices(std::move(graph), merge_radius);
  graph = break_short_cycles(std::move(graph), parameters.max_short_cycle_edges);
  GapClosingParameters closing;
  const double closing_edge = median_edge_length(graph);
  closing.max_gap = parameters.gap_closing_factor * closing_edge;
  closing.doubled_tail_radius = parameters.doubled_tail_factor * closing_edge;
  graph = close_gaps(std::move(graph), closing);
  cut_long_edges(long_edges);
  graph = clean_up(std::move(graph), cleaning);
  // The spikes go before the slide too: a chain that reaches the corner over another
  // crease would otherwise slide along that crease, away from the corner (cube, 20k
  // points: 30 -> 31 of 32 samplings with six faces bounded; bench/README).
  graph = remove_spikes_at_junctions(std::move(graph), parameters.max_spike_angle_degrees);
  graph = slide_junctions_to_corners(std::move(graph));
  {
    // Junctions onto the meeting point of their chains' lines; two that meet at one
    // corner then coincide and merge.
    const double edge = median_edge_length(graph);
    const double tolerance = parameters.junction_line_tolerance * edge;
    std::size_t moved = 0;
    graph = place_junctions_at_corners(std::move(graph), parameters.junction_shift_factor * edge,
                                       tolerance, &moved);
    if (moved > 0) graph = merge_close_vertices(std::move(graph), tolerance);
  }
  graph = remove_spikes_at_junctions(std::move(graph), parameters.max_spike_angle_degrees);
  graph = clean_up(std::move(graph), cleaning);
  if (parameters.max_edge_spacings > 0) {
    // Ours (issue 12): no edge across empty space; a long edge over the surface is split,
    // so that no output edge is longer than max_edge_spacings.
    LongEdgeParameters last = long_edges;
    last.split_sampled = true;
    // As measured before the probes (max_edge_spacings 8 then): on the noisy clean suite
    // the edges beyond twice the limit are false lines across faces.
    last.remove_beyond = 2 * parameters.max_edge_spacings;
    if (cut_long_edges(last) > 0) graph = clean_up(std::move(graph), cleaning);
  }
  {
    // Item 8: the ends left beside another line (or end) after the splits join it. Only
    // cycles longer than the short ones break_short_cycles breaks are closed this way; a
    // line that joins another may leave a short branch, which step 6 prunes.
    std::size_t joined = 0;
    graph = join_ends_to_nearby_vertices(
        std::move(graph), parameters.end_join_factor * median_edge_length(graph),
        parameters.max_short_cycle_edges, &joined);
    if (joined > 0) graph = clean_up(std::move(graph), cleaning);
  }
  // Ours (issue 12): the border of the scanned region is no crease.
  if (parameters.drop_border_lines) {
    if (context.border == nullptr)
      throw std::logic_error("polish: drop_border_lines needs the data border");
    report.border_vertex_count = remove_border_vertices(
        graph, *context.border, context.step1.one_rings, context.step1.segmentation);
    graph = clean_up(std::move(graph), cleaning);
  }
  return graph;
}

}  // namespace featurelines
