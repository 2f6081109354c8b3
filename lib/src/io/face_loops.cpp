// The face loops of the line graph: the closed cycles that bound the part's surface patches.
// The lines lie on a surface, so the graph comes with an embedding: around each junction
// the lines leave in a cyclic order, seen from outside the part. Tracing the faces of that
// embedding (from each line, turn to the next one in the order) gives one cycle per patch.
#include "featurelines/pipeline.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace featurelines {
namespace {

struct LineGraph {
  std::vector<Edge> ends;                   // per edge: its two vertices
  std::vector<std::vector<Index>> incident; // per vertex: its edges (alive ones)
};

Index other_end(const LineGraph& g, Index edge, Index v) {
  return g.ends[edge].first == v ? g.ends[edge].second : g.ends[edge].first;
}

// Removes the edges that bound no patch: trees hanging off the cycles (open ends peeled
// vertex by vertex) and bridges between cycles (Tarjan's low-link), until none is left.
void keep_cycle_edges(LineGraph& g, std::vector<char>& alive) {
  const std::size_t n = g.incident.size();
  auto rebuild = [&] {
    for (auto& list : g.incident) list.clear();
    for (Index e = 0; e < g.ends.size(); ++e)
      if (alive[e]) {
        g.incident[g.ends[e].first].push_back(e);
        g.incident[g.ends[e].second].push_back(e);
      }
  };
  for (bool changed = true; changed;) {
    changed = false;
    rebuild();
    // Open ends.
    std::vector<Index> degree(n), stack;
    for (Index v = 0; v < n; ++v) {
      degree[v] = static_cast<Index>(g.incident[v].size());
      if (degree[v] == 1) stack.push_back(v);
    }
    while (!stack.empty()) {
      const Index v = stack.back();
      stack.pop_back();
      for (Index e : g.incident[v])
        if (alive[e]) {
          alive[e] = 0;
          changed = true;
          const Index w = other_end(g, e, v);
          if (--degree[w] == 1) stack.push_back(w);
          --degree[v];
        }
    }
    rebuild();
    // Bridges: an edge whose far side cannot reach above it without it.
    std::vector<Index> order(n, 0), low(n, 0);
    Index time = 0;
    struct Frame {
      Index v, parent_edge, next;
    };
    std::vector<Frame> dfs;
    for (Index root = 0; root < n; ++root) {
      if (order[root] != 0 || g.incident[root].empty()) continue;
      order[root] = low[root] = ++time;
      dfs.push_back({root, ~Index(0), 0});
      while (!dfs.empty()) {
        Frame& f = dfs.back();
        if (f.next < g.incident[f.v].size()) {
          const Index e = g.incident[f.v][f.next++];
          if (e == f.parent_edge) continue;
          const Index w = other_end(g, e, f.v);
          if (order[w] == 0) {
            order[w] = low[w] = ++time;
            dfs.push_back({w, e, 0});
          } else {
            low[f.v] = std::min(low[f.v], order[w]);
          }
        } else {
          const Frame done = f;
          dfs.pop_back();
          if (!dfs.empty()) {
            const Index parent = dfs.back().v;
            low[parent] = std::min(low[parent], low[done.v]);
            if (low[done.v] > order[parent]) {
              alive[done.parent_edge] = 0;
              changed = true;
            }
          }
        }
      }
    }
  }
  rebuild();
}

// The direction in which an edge leaves v, taken a few edges along its chain, so that the
// small wiggles of a line next to a junction do not decide the order around it.
Eigen::Vector3d leaving_direction(const LineGraph& g, const LineMesh& lines, Index v,
                                  Index edge) {
  auto position = [&](Index u) {
    const Vec3& p = lines.point(LineMesh::VertexHandle(static_cast<int>(u)));
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  Index at = other_end(g, edge, v), via = edge;
  for (int step = 1; step < 3 && g.incident[at].size() == 2 && at != v; ++step) {
    via = g.incident[at][0] == via ? g.incident[at][1] : g.incident[at][0];
    at = other_end(g, via, at);
  }
  const Eigen::Vector3d d = position(at) - position(v);
  const double length = d.norm();
  return length > 0 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::Zero();
}

// Orders the edges at a junction counter-clockwise around its outward normal. The normal:
// where the lines leave in one plane (a T, or a crease ending on another), that plane's
// normal; where they form a tripod (a corner of three creases), their mean direction. It
// points away from the centroid of the lines, the outside of a part that is about convex
// (or star-shaped), which makes the orientation agree from junction to junction.
void order_around_junction(const LineGraph& g, const LineMesh& lines, Index v,
                           const Eigen::Vector3d& centroid, std::vector<Index>& edges) {
  std::vector<Eigen::Vector3d> d;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Index e : edges) {
    d.push_back(leaving_direction(g, lines, v, e));
    scatter += d.back() * d.back().transpose();
    sum += d.back();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  if (lambda(0) > 0.3 * lambda(1) && sum.norm() > 1e-3 * double(edges.size()))
    normal = sum.normalized();
  const Vec3& p = lines.point(LineMesh::VertexHandle(static_cast<int>(v)));
  if (normal.dot(Eigen::Vector3d(p[0], p[1], p[2]) - centroid) < 0) normal = -normal;

  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d w = normal.cross(u);
  std::vector<std::pair<double, Index>> by_angle;
  for (std::size_t i = 0; i < edges.size(); ++i)
    by_angle.emplace_back(std::atan2(d[i].dot(w), d[i].dot(u)), edges[i]);
  std::sort(by_angle.begin(), by_angle.end());
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = by_angle[i].second;
}

// The faces of the embedding: each dart (edge e from ends[e].first: 2e, from ends[e].second:
// 2e+1) lies on one face; arriving at v over edge e, a face leaves over the edge after e in
// v's order (before it where v's order is reversed). Returns the darts of each face.
std::vector<std::vector<Index>> trace_faces(const LineGraph& g, const std::vector<char>& alive,
                                            const std::vector<char>& reversed) {
  std::vector<char> traced(2 * g.ends.size(), 0);
  std::vector<std::vector<Index>> faces;
  for (Index start = 0; start < traced.size(); ++start) {
    if (!alive[start / 2] || traced[start]) continue;
    std::vector<Index> face;
    for (Index dart = start; !traced[dart];) {
      traced[dart] = 1;
      face.push_back(dart);
      const Index e = dart / 2;
      const Index to = dart % 2 == 0 ? g.ends[e].second : g.ends[e].first;
      const auto& around = g.incident[to];
      const std::size_t at = static_cast<std::size_t>(
          std::find(around.begin(), around.end(), e) - around.begin());
      const std::size_t k = around.size();
      const Index next = around[reversed[to] ? (at + k - 1) % k : (at + 1) % k];
      dart = 2 * next + (g.ends[next].first == to ? 0 : 1);
    }
    faces.push_back(std::move(face));
  }
  return faces;
}

}  // namespace

std::vector<std::vector<Index>> face_loops(const LineMesh& lines) {
  const std::size_t n = lines.n_vertices();
  LineGraph g;
  g.incident.resize(n);
  for (auto e : lines.edges()) {
    const auto h = lines.halfedge_handle(e, 0);
    g.ends.emplace_back(static_cast<Index>(lines.from_vertex_handle(h).idx()),
                        static_cast<Index>(lines.to_vertex_handle(h).idx()));
  }
  std::vector<char> alive(g.ends.size(), 1);
  keep_cycle_edges(g, alive);

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::size_t used = 0;
  for (Index v = 0; v < n; ++v)
    if (!g.incident[v].empty()) {
      const Vec3& p = lines.point(LineMesh::VertexHandle(static_cast<int>(v)));
      centroid += Eigen::Vector3d(p[0], p[1], p[2]);
      ++used;
    }
  if (used == 0) return {};
  centroid /= double(used);
  for (Index v = 0; v < n; ++v)
    if (g.incident[v].size() > 2) order_around_junction(g, lines, v, centroid, g.incident[v]);

  // The orientation from the centroid is a guess that fails at some concave corners. The
  // right orientation of every junction makes the most faces (Euler: F = E - V + 2 on a
  // sphere, fewer on a surface of higher genus, which a wrong turn at a junction makes), so
  // reverse junctions while that adds faces.
  std::vector<char> reversed(n, 0);
  std::size_t face_count = trace_faces(g, alive, reversed).size();
  // Candidate moves: reverse one junction, or two joined by a chain (two wrong neighbours,
  // e.g. both ends of a concave crease, may each add no face alone).
  std::vector<std::vector<Index>> moves;
  for (Index v = 0; v < n; ++v) {
    if (g.incident[v].size() < 3) continue;
    moves.push_back({v});
    for (Index e : g.incident[v]) {
      Index at = other_end(g, e, v), via = e;
      while (g.incident[at].size() == 2 && at != v) {
        via = g.incident[at][0] == via ? g.incident[at][1] : g.incident[at][0];
        at = other_end(g, via, at);
      }
      if (at > v && g.incident[at].size() >= 3) moves.push_back({v, at});
    }
  }
  std::sort(moves.begin(), moves.end());
  moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
  for (bool improved = true; improved;) {
    improved = false;
    for (const auto& move : moves) {
      for (Index v : move) reversed[v] ^= 1;
      const std::size_t count = trace_faces(g, alive, reversed).size();
      if (count > face_count) {
        face_count = count;
        improved = true;
      } else {
        for (Index v : move) reversed[v] ^= 1;
      }
    }
  }

  std::vector<std::vector<Index>> loops;
  std::map<std::vector<Index>, bool> seen;  // sorted edge sets of the loops returned
  for (const auto& face : trace_faces(g, alive, reversed)) {
    std::vector<Index> loop, edges;
    for (Index dart : face) {
      loop.push_back(dart % 2 == 0 ? g.ends[dart / 2].first : g.ends[dart / 2].second);
      edges.push_back(dart / 2);
    }
    std::vector<Index> sorted_vertices = loop;
    std::sort(sorted_vertices.begin(), sorted_vertices.end());
    // A face that touches itself (twice through a vertex) bounds no single patch.
    if (std::adjacent_find(sorted_vertices.begin(), sorted_vertices.end()) !=
        sorted_vertices.end())
      continue;
    std::sort(edges.begin(), edges.end());
    if (loop.size() < 3 || !seen.emplace(edges, true).second) continue;
    loop.push_back(loop.front());
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace featurelines
