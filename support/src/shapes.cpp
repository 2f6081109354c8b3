// CAD-like shapes built as prisms (a planar profile extruded along z), with their exact
// sharp curves. Curved walls are tessellated finely so the sampled surface is close to the
// exact one; the truth curves are the tessellated rims, which lie on the exact circles.
#include "featurelines/tools/shapes.h"

#include "featurelines/errors.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace featurelines::tools {
namespace {

/// Facets around a full circle: 2.8 degrees between neighbouring wall facets, far below any
/// crease threshold, and the chord is within 1.5e-4 of a radius-0.5 circle.
constexpr int kCircleSegments = 128;

struct P2 {
  double x, y;
};

/// A closed profile, counter-clockwise; `sharp[i]` says whether the wall has a crease along
/// the extrusion direction at vertex i (a polygon corner) or not (a tangent-continuous
/// point of a circle or a fillet).
struct Profile {
  std::vector<P2> points;
  std::vector<bool> sharp;
  void add(double x, double y, bool is_sharp) {
    points.push_back({x, y});
    sharp.push_back(is_sharp);
  }
};

double cross2(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool inside_triangle(const P2& p, const P2& a, const P2& b, const P2& c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

/// Ear clipping of a simple counter-clockwise polygon: triangles as index triples, CCW.
std::vector<std::array<Index, 3>> triangulate(const std::vector<P2>& polygon) {
  std::vector<Index> remaining(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) remaining[i] = static_cast<Index>(i);
  std::vector<std::array<Index, 3>> triangles;
  while (remaining.size() > 3) {
    bool clipped = false;
    const std::size_t n = remaining.size();
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const Index a = remaining[(i + n - 1) % n], b = remaining[i], c = remaining[(i + 1) % n];
      if (cross2(polygon[a], polygon[b], polygon[c]) <= 0) continue;  // reflex or flat
      bool empty = true;
      for (Index q : remaining)
        if (q != a && q != b && q != c &&
            inside_triangle(polygon[q], polygon[a], polygon[b], polygon[c])) {
          empty = false;
          break;
        }
      if (!empty) continue;
      triangles.push_back({a, b, c});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw InvalidInput("shape profile is not a simple counter-clockwise polygon.");
  }
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

/// Appends a ring of profile points at height z; returns the index of its first vertex.
Index add_ring(TriangleMesh& mesh, const std::vector<P2>& ring, double z) {
  const auto first = static_cast<Index>(mesh.vertices.size());
  for (const P2& p : ring)
    mesh.vertices.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y),
                               static_cast<float>(z));
  return first;
}

/// Wall quads between two rings of n vertices; with a CCW ring the normals point outwards
/// (to the right of the direction of travel), with a CW ring towards the inside.
void add_wall(TriangleMesh& mesh, Index bottom, Index top, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const Index j = static_cast<Index>((i + 1) % n);
    const Index b0 = bottom + static_cast<Index>(i), b1 = bottom + j;
    const Index t0 = top + static_cast<Index>(i), t1 = top + j;
    mesh.triangles.push_back({b0, b1, t1});
    mesh.triangles.push_back({b0, t1, t0});
  }
}

std::vector<Vec3> ring_curve(const TriangleMesh& mesh, Index first, std::size_t n) {
  std::vector<Vec3> curve;
  for (std::size_t i = 0; i < n; ++i) curve.push_back(mesh.vertices[first + i]);
  curve.push_back(mesh.vertices[first]);  // closed
  return curve;
}

/// The profile extruded from z0 to z1: walls, two flat caps, and the sharp curves (both
/// cap outlines, closed, and a straight crease at every sharp profile corner).
Shape extrude(const std::string& name, const Profile& profile, double z0, double z1) {
  Shape shape;
  shape.name = name;
  TriangleMesh& mesh = shape.mesh;
  const std::size_t n = profile.points.size();
  const Index bottom = add_ring(mesh, profile.points, z0);
  const Index top = add_ring(mesh, profile.points, z1);
  add_wall(mesh, bottom, top, n);
  for (const auto& t : triangulate(profile.points)) {
    mesh.triangles.push_back({top + t[0], top + t[1], top + t[2]});
    mesh.triangles.push_back({bottom + t[0], bottom + t[2], bottom + t[1]});  // faces -z
  }
  shape.sharp_curves.push_back(ring_curve(mesh, bottom, n));
  shape.sharp_curves.push_back(ring_curve(mesh, top, n));
  for (std::size_t i = 0; i < n; ++i)
    if (profile.sharp[i])
      shape.sharp_curves.push_back({mesh.vertices[bottom + i], mesh.vertices[top + i]});
  return shape;
}

std::vector<P2> circle(double radius, bool counter_clockwise) {
  std::vector<P2> ring;
  for (int i = 0; i < kCircleSegments; ++i) {
    const double a = 2.0 * M_PI * i / kCircleSegments * (counter_clockwise ? 1 : -1);
    ring.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return ring;
}


// ---------------------------------------------------------------------------------------
// Curved surfaces. Tessellated finely (facet angles of 1-3 degrees), so that the facets'
// own creases are far below any crease threshold.

struct D3 {
  double x, y, z;
};
Vec3 to_vec(const D3& p) {
  return Vec3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
}

/// A surface over the cube [-1,1]^3's boundary lattice (n divisions per edge), each lattice
/// point mapped through `place` (its unit direction in, a surface point out): closed
/// star-shaped surfaces without poles. `vertex(i, j, k)` gives the vertex of a lattice point.
class CubeLattice {
 public:
  CubeLattice(int n, const std::function<D3(const D3&)>& place) : n_(n) {
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side <= n; side += n) {
        // Face `axis` = side; (a, b) run over the two other axes, right-handed outwards.
        const int a_axis = (axis + 1) % 3, b_axis = (axis + 2) % 3;
        for (int a = 0; a < n; ++a)
          for (int b = 0; b < n; ++b) {
            Index q[4];
            const int da[4] = {0, 1, 1, 0}, db[4] = {0, 0, 1, 1};
            for (int c = 0; c < 4; ++c) {
              int ijk[3];
              ijk[axis] = side;
              ijk[a_axis] = a + da[c];
              ijk[b_axis] = b + db[c];
              q[c] = vertex(ijk[0], ijk[1], ijk[2], place);
            }
            if (side == n) {
              mesh_.triangles.push_back({q[0], q[1], q[2]});
              mesh_.triangles.push_back({q[0], q[2], q[3]});
            } else {
              mesh_.triangles.push_back({q[0], q[2], q[1]});
              mesh_.triangles.push_back({q[0], q[3], q[2]});
            }
          }
      }
  }
  Index vertex(int i, int j, int k) const { return ids_.at(key(i, j, k)); }
  TriangleMesh& mesh() { return mesh_; }

 private:
  long key(int i, int j, int k) const { return (long(i) * (n_ + 1) + j) * (n_ + 1) + k; }
  Index vertex(int i, int j, int k, const std::function<D3(const D3&)>& place) {
    auto [it, inserted] = ids_.emplace(key(i, j, k), static_cast<Index>(mesh_.vertices.size()));
    if (inserted) {
      D3 d{2.0 * i / n_ - 1, 2.0 * j / n_ - 1, 2.0 * k / n_ - 1};
      const double l = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      mesh_.vertices.push_back(to_vec(place({d.x / l, d.y / l, d.z / l})));
    }
    return it->second;
  }
  int n_;
  TriangleMesh mesh_;
  std::map<long, Index> ids_;
};

/// A grid surface (u, v) in [0,1]^2 with nu x nv cells; a wrapped direction joins its last
/// row to its first. Returns the index of the first vertex; vertex (i, j) is first + i * cols + j.
Index add_grid(TriangleMesh& mesh, int nu, int nv, bool wrap_u, bool wrap_v,
               const std::function<D3(double, double)>& place) {
  const auto first = static_cast<Index>(mesh.vertices.size());
  const int rows = wrap_u ? nu : nu + 1, cols = wrap_v ? nv : nv + 1;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) mesh.vertices.push_back(to_vec(place(double(i) / nu, double(j) / nv)));
  const auto at = [&](int i, int j) {
    return first + static_cast<Index>((i % rows) * cols + (j % cols));
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return first;
}

/// A point of a tube of radius r around the circle of radius `bend` in the xy-plane, at
/// angle u along the circle and v around the tube.
D3 tube_point(double bend, double r, double u, double v) {
  const double rho = bend + r * std::cos(v);
  return {rho * std::cos(u), rho * std::sin(u), r * std::sin(v)};
}

/// Two triangles covering the axis-aligned rectangle [x0, x1] x [y0, y1] at height z,
/// facing +z if `up`, else -z.
void add_rectangle(TriangleMesh& mesh, double x0, double x1, double y0, double y1, double z,
                   bool up) {
  const Index a = add_ring(mesh, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, z);
  if (up) {
    mesh.triangles.push_back({a, a + 1, a + 2});
    mesh.triangles.push_back({a, a + 2, a + 3});
  } else {
    mesh.triangles.push_back({a, a + 2, a + 1});
    mesh.triangles.push_back({a, a + 3, a + 2});
  }
}

/// The rectangle [x0, x1] x [y0, y1] at height z minus the `holes` (axis-aligned
/// rectangles {x0, x1, y0, y1} inside it), as the rectangles of the grid their sides make.
/// Vertices are not shared (T-junctions): the triangles only need to cover the surface
/// for sampling.
void add_rectangle_with_holes(TriangleMesh& mesh, double x0, double x1, double y0, double y1,
                              double z, bool up, const std::vector<std::array<double, 4>>& holes) {
  std::vector<double> xs{x0, x1}, ys{y0, y1};
  for (const auto& h : holes) {
    xs.insert(xs.end(), {h[0], h[1]});
    ys.insert(ys.end(), {h[2], h[3]});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      if (!(xs[i + 1] > xs[i]) || !(ys[j + 1] > ys[j])) continue;
      const double cx = (xs[i] + xs[i + 1]) / 2, cy = (ys[j] + ys[j + 1]) / 2;
      bool in_hole = false;
      for (const auto& h : holes) in_hole |= cx > h[0] && cx < h[1] && cy > h[2] && cy < h[3];
      if (!in_hole) add_rectangle(mesh, xs[i], xs[i + 1], ys[j], ys[j + 1], z, up);
    }
}

constexpr double kTubeBend = 0.6, kTubeSweep = M_PI;

}  // namespace

Shape make_cube(double size) {
  if (!(size > 0) || !std::isfinite(size)) throw InvalidInput("make_cube: size must be > 0.");
  const double h = size / 2;
  Profile square;
  square.add(-h, -h, true);
  square.add(h, -h, true);
  square.add(h, h, true);
  square.add(-h, h, true);
  return extrude("cube", square, -h, h);
}

Shape make_stepped_block() {
  // An L-shaped profile: a 1.2 x 0.8 block with a 0.6 x 0.4 step cut off one side;
  // extruded over 0.7. The step's inner (concave) corner is a crease too.
  Profile step;
  step.add(-0.6, -0.4, true);
  step.add(0.6, -0.4, true);
  step.add(0.6, 0.0, true);
  step.add(0.0, 0.0, true);
  step.add(0.0, 0.4, true);
  step.add(-0.6, 0.4, true);
  return extrude("stepped_block", step, -0.35, 0.35);
}

Shape make_cylinder() {
  Profile disc;
  for (const P2& p : circle(0.5, true)) disc.add(p.x, p.y, false);
  return extrude("cylinder", disc, -0.5, 0.5);
}

Shape make_cylinder_with_hole() {
  Shape shape;
  shape.name = "cylinder_with_hole";
  TriangleMesh& mesh = shape.mesh;
  const std::size_t n = kCircleSegments;
  const auto outer = circle(0.5, true);
  const auto inner = circle(0.2, false);  // clockwise: the hole's wall faces the axis
  const Index ob = add_ring(mesh, outer, -0.5), ot = add_ring(mesh, outer, 0.5);
  const Index ib = add_ring(mesh, inner, -0.5), it = add_ring(mesh, inner, 0.5);
  add_wall(mesh, ob, ot, n);
  add_wall(mesh, ib, it, n);
  // Annular caps. Inner vertex k sits at angle -k, i.e. at the outer vertex (n - k) % n.
  auto inner_at = [n](Index first, std::size_t i) {
    return first + static_cast<Index>((n - i % n) % n);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1;
    const Index o0t = ot + static_cast<Index>(i), o1t = ot + static_cast<Index>(j % n);
    const Index i0t = inner_at(it, i), i1t = inner_at(it, j);
    mesh.triangles.push_back({i0t, o0t, o1t});  // top cap faces +z
    mesh.triangles.push_back({i0t, o1t, i1t});
    const Index o0b = ob + static_cast<Index>(i), o1b = ob + static_cast<Index>(j % n);
    const Index i0b = inner_at(ib, i), i1b = inner_at(ib, j);
    mesh.triangles.push_back({i0b, o1b, o0b});  // bottom cap faces -z
    mesh.triangles.push_back({i0b, i1b, o1b});
  }
  shape.sharp_curves.push_back(ring_curve(mesh, ob, n));
  shape.sharp_curves.push_back(ring_curve(mesh, ot, n));
  shape.sharp_curves.push_back(ring_curve(mesh, ib, n));
  shape.sharp_curves.push_back(ring_curve(mesh, it, n));
  return shape;
}

Shape make_rounded_and_sharp_part() {
  // Profile: a 1.0 x 0.6 rectangle whose upper right corner is a quarter circle of radius
  // 0.15; extruded over 0.8. The fillet meets its neighbouring walls tangentially, so its two
  // seams are not creases; its outline on both caps is (the caps meet it at 90 degrees).
  constexpr double w = 1.0, h = 0.6, r = 0.15;
  constexpr int arc_segments = kCircleSegments / 4;
  Profile part;
  part.add(-w / 2, -h / 2, true);
  part.add(w / 2, -h / 2, true);
  for (int i = 0; i <= arc_segments; ++i) {
    const double a = 0.5 * M_PI * i / arc_segments;
    part.add(w / 2 - r + r * std::cos(a), h / 2 - r + r * std::sin(a), false);
  }
  part.add(-w / 2, h / 2, true);
  return extrude("rounded_and_sharp_part", part, -0.4, 0.4);
}

Shape make_shallow_crease(double crease_degrees) {
  if (!(crease_degrees > 0 && crease_degrees < 90))
    throw InvalidInput("make_shallow_crease: the crease angle must be in (0, 90) degrees.");
  // A slab 1.6 wide, 0.15 thick at its sides, whose top is two planes each tilted by half
  // the crease angle, so their normals meet at `crease_degrees` along the ridge x = 0.
  constexpr double half_width = 0.8, side_height = 0.15;
  const double ridge = side_height + half_width * std::tan(0.5 * crease_degrees * M_PI / 180.0);
  Profile roof;
  roof.add(-half_width, 0.0, true);
  roof.add(half_width, 0.0, true);
  roof.add(half_width, side_height, true);
  roof.add(0.0, ridge, true);
  roof.add(-half_width, side_height, true);
  return extrude("shallow_crease", roof, -0.6, 0.6);
}

Shape make_phone() {
  // The body: a 0.5 x 1.0 slab 0.12 thick whose four vertical edges are fillets of radius
  // 0.08 (no crease there); the outlines of its flat top and bottom are creases.
  constexpr double w = 0.5, h = 1.0, z0 = -0.06, z1 = 0.06, r = 0.08;
  constexpr int arc_segments = kCircleSegments / 4;
  Shape shape;
  shape.name = "phone";
  TriangleMesh& mesh = shape.mesh;
  const double cx[4] = {w / 2 - r, -w / 2 + r, -w / 2 + r, w / 2 - r};
  const double cy[4] = {h / 2 - r, h / 2 - r, -h / 2 + r, -h / 2 + r};
  std::vector<P2> outline;
  for (int corner = 0; corner < 4; ++corner)
    for (int i = 0; i <= arc_segments; ++i) {
      const double a = 0.5 * M_PI * (corner + double(i) / arc_segments);
      outline.push_back({cx[corner] + r * std::cos(a), cy[corner] + r * std::sin(a)});
    }
  const std::size_t n = outline.size();
  const Index bottom = add_ring(mesh, outline, z0), top = add_ring(mesh, outline, z1);
  add_wall(mesh, bottom, top, n);
  for (const auto& t : triangulate(outline))
    mesh.triangles.push_back({bottom + t[0], bottom + t[2], bottom + t[1]});
  shape.sharp_curves.push_back(ring_curve(mesh, bottom, n));
  shape.sharp_curves.push_back(ring_curve(mesh, top, n));
  // The top: the two rounded ends as polygons, the straight band between them as a grid of
  // rectangles around the buttons. corner 0 = top right, 1 = top left, 2 and 3 below.
  constexpr double band0 = -0.40, band1 = 0.40;
  for (int end = 0; end < 2; ++end) {
    std::vector<P2> cap;
    const double y = end == 0 ? band0 : band1;
    cap.push_back({end == 0 ? -w / 2 : w / 2, y});
    for (int k = 0; k < 2; ++k) {
      const int corner = end == 0 ? 2 + k : k;
      for (int i = 0; i <= arc_segments; ++i) {
        const double a = 0.5 * M_PI * (corner + double(i) / arc_segments);
        cap.push_back({cx[corner] + r * std::cos(a), cy[corner] + r * std::sin(a)});
      }
    }
    cap.push_back({end == 0 ? w / 2 : -w / 2, y});
    const Index first = add_ring(mesh, cap, z1);
    for (const auto& t : triangulate(cap))
      mesh.triangles.push_back({first + t[0], first + t[1], first + t[2]});
  }
  // The buttons: a keypad of 3 x 4 keys 0.1 x 0.07 raised by 0.02 and a wide key above it;
  // their top outlines (convex) and base outlines (concave) and vertical edges are creases.
  std::vector<std::array<double, 4>> keys;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 3; ++col) {
      const double x = -0.14 + 0.14 * col, y = -0.32 + 0.12 * row;
      keys.push_back({x - 0.05, x + 0.05, y - 0.035, y + 0.035});
    }
  keys.push_back({-0.15, 0.15, 0.17, 0.25});
  add_rectangle_with_holes(mesh, -w / 2, w / 2, band0, band1, z1, true, keys);
  constexpr double key_top = z1 + 0.02;
  for (const auto& k : keys) {
    const std::vector<P2> ring{{k[0], k[2]}, {k[1], k[2]}, {k[1], k[3]}, {k[0], k[3]}};
    const Index b = add_ring(mesh, ring, z1), t = add_ring(mesh, ring, key_top);
    add_wall(mesh, b, t, 4);
    add_rectangle(mesh, k[0], k[1], k[2], k[3], key_top, true);
    shape.sharp_curves.push_back(ring_curve(mesh, b, 4));
    shape.sharp_curves.push_back(ring_curve(mesh, t, 4));
    for (Index i = 0; i < 4; ++i)
      shape.sharp_curves.push_back({mesh.vertices[b + i], mesh.vertices[t + i]});
  }
  return shape;
}

Shape make_pump_housing() {
  // A 1.2 x 0.8 x 0.6 block with two vertical through bores of radius 0.15 at x = +-0.3:
  // the block's 12 edges and the 4 bore rims are creases.
  constexpr double w = 1.2, h = 0.8, z0 = -0.3, z1 = 0.3, radius = 0.15, half_cell = 0.25;
  const double centres[2] = {-0.3, 0.3};
  Shape shape;
  shape.name = "pump_housing";
  TriangleMesh& mesh = shape.mesh;
  const std::vector<P2> box{{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  const Index bottom = add_ring(mesh, box, z0), top = add_ring(mesh, box, z1);
  add_wall(mesh, bottom, top, 4);
  shape.sharp_curves.push_back(ring_curve(mesh, bottom, 4));
  shape.sharp_curves.push_back(ring_curve(mesh, top, 4));
  for (Index i = 0; i < 4; ++i)
    shape.sharp_curves.push_back({mesh.vertices[bottom + i], mesh.vertices[top + i]});
  std::vector<std::array<double, 4>> cells;
  for (double c : centres) cells.push_back({c - half_cell, c + half_cell, -half_cell, half_cell});
  for (double z : {z0, z1}) {
    const bool up = z == z1;
    add_rectangle_with_holes(mesh, -w / 2, w / 2, -h / 2, h / 2, z, up, cells);
    // Around each bore: the square cell minus the disc, as a strip between the circle and
    // its radial projection onto the square (which passes through the square's corners:
    // 128 ring points, a multiple of 8).
    for (double c : centres) {
      std::vector<P2> circle_ring, square_ring;
      for (const P2& p : circle(radius, true)) {
        circle_ring.push_back({c + p.x, p.y});
        const double scale = half_cell / std::max(std::abs(p.x), std::abs(p.y));
        square_ring.push_back({c + p.x * scale, p.y * scale});
      }
      const Index in = add_ring(mesh, circle_ring, z), out = add_ring(mesh, square_ring, z);
      const std::size_t n = circle_ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Index j = static_cast<Index>((i + 1) % n), k = static_cast<Index>(i);
        if (up) {
          mesh.triangles.push_back({in + k, out + k, out + j});
          mesh.triangles.push_back({in + k, out + j, in + j});
        } else {
          mesh.triangles.push_back({in + k, out + j, out + k});
          mesh.triangles.push_back({in + k, in + j, out + j});
        }
      }
      shape.sharp_curves.push_back(ring_curve(mesh, in, n));
    }
  }
  // The bore walls, facing the axis (clockwise rings).
  for (double c : centres) {
    std::vector<P2> ring;
    for (const P2& p : circle(radius, false)) ring.push_back({c + p.x, p.y});
    const Index b = add_ring(mesh, ring, z0), t = add_ring(mesh, ring, z1);
    add_wall(mesh, b, t, ring.size());
  }
  return shape;
}

std::vector<Shape> all_shapes() {
  return {make_cube(), make_stepped_block(), make_cylinder(), make_cylinder_with_hole(),
          make_rounded_and_sharp_part(), make_shallow_crease()};
}

Shape make_filleted_box(double fillet) {
  constexpr double w = 0.8, h = 0.6;
  if (!(fillet > 0 && fillet < h / 2)) throw InvalidInput("make_filleted_box: fillet must be in (0, 0.3).");
  constexpr int arc_segments = kCircleSegments / 4;
  Profile box;
  const double cx[4] = {w / 2 - fillet, -w / 2 + fillet, -w / 2 + fillet, w / 2 - fillet};
  const double cy[4] = {h / 2 - fillet, h / 2 - fillet, -h / 2 + fillet, -h / 2 + fillet};
  for (int corner = 0; corner < 4; ++corner)
    for (int i = 0; i <= arc_segments; ++i) {
      const double a = 0.5 * M_PI * (corner + double(i) / arc_segments);
      box.add(cx[corner] + fillet * std::cos(a), cy[corner] + fillet * std::sin(a), false);
    }
  return extrude("filleted_box", box, -0.6, 0.6);
}

Shape make_bent_tube_with_rims() {
  constexpr double outer = 0.15, inner = 0.10;
  constexpr int nu = 160, nv = 128;
  Shape shape;
  shape.name = "bent_tube_with_rims";
  TriangleMesh& mesh = shape.mesh;
  const Index o = add_grid(mesh, nu, nv, false, true, [&](double u, double v) {
    return tube_point(kTubeBend, outer, kTubeSweep * u, 2 * M_PI * v);
  });
  const Index in = add_grid(mesh, nu, nv, false, true, [&](double u, double v) {
    return tube_point(kTubeBend, inner, kTubeSweep * u, -2 * M_PI * v);
  });
  // Inner vertex j sits at angle -j: the outer vertex (nv - j) % nv.
  const auto inner_at = [&](int i, int j) { return in + static_cast<Index>(i * nv + (nv - j % nv) % nv); };
  for (int i : {0, nu}) {
    for (int j = 0; j < nv; ++j) {
      const Index o0 = o + static_cast<Index>(i * nv + j), o1 = o + static_cast<Index>(i * nv + (j + 1) % nv);
      mesh.triangles.push_back({inner_at(i, j), o1, o0});
      mesh.triangles.push_back({inner_at(i, j), inner_at(i, j + 1), o1});
    }
    std::vector<Vec3> outer_rim, inner_rim;
    for (int j = 0; j <= nv; ++j) {
      outer_rim.push_back(mesh.vertices[o + static_cast<Index>(i * nv + j % nv)]);
      inner_rim.push_back(mesh.vertices[inner_at(i, j)]);
    }
    shape.sharp_curves.push_back(outer_rim);
    shape.sharp_curves.push_back(inner_rim);
  }
  return shape;
}

Shape make_ridged_sphere() {
  constexpr int n = 64;
  constexpr double offset = 0.5;  // the ball of face +x is centred at -offset * x
  Shape shape;
  shape.name = "ridged_sphere";
  CubeLattice lattice(n, [&](const D3& u) {
    // The intersection of the balls: along the ray, the nearest exit.
    double t = 1e30;
    const double comp[3] = {u.x, u.y, u.z};
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) {
        const double uc = -sign * offset * comp[axis];  // u . centre
        t = std::min(t, uc + std::sqrt(uc * uc - offset * offset + 1.0));
      }
    return D3{t * u.x, t * u.y, t * u.z};
  });
  shape.mesh = lattice.mesh();
  // The ridges are the images of the cube's 12 edges.
  for (int axis = 0; axis < 3; ++axis)
    for (int a : {0, n})
      for (int b : {0, n}) {
        std::vector<Vec3> ridge;
        for (int t = 0; t <= n; ++t) {
          int ijk[3];
          ijk[axis] = t;
          ijk[(axis + 1) % 3] = a;
          ijk[(axis + 2) % 3] = b;
          ridge.push_back(shape.mesh.vertices[lattice.vertex(ijk[0], ijk[1], ijk[2])]);
        }
        shape.sharp_curves.push_back(ridge);
      }
  return shape;
}

std::vector<Shape> curved_shapes() {
  return {make_filleted_box(), make_bent_tube_with_rims(), make_ridged_sphere()};
}

Shape make_torus() {
  Shape shape;
  shape.name = "torus";
  add_grid(shape.mesh, 256, 128, true, true, [](double u, double v) {
    return tube_point(0.5, 0.2, 2 * M_PI * u, 2 * M_PI * v);
  });
  return shape;
}

Shape make_sphere() {
  Shape shape;
  shape.name = "sphere";
  shape.mesh = CubeLattice(64, [](const D3& u) { return D3{0.5 * u.x, 0.5 * u.y, 0.5 * u.z}; }).mesh();
  return shape;
}

Shape make_smooth_bent_tube() {
  constexpr double r = 0.15;
  constexpr int caps = 32, along = 160, around = 128;
  Shape shape;
  shape.name = "smooth_bent_tube";
  // Rows: the first hemispherical end from its pole, the tube, the second end to its pole
  // (the pole rows are single points: their triangles have no area and get no samples).
  add_grid(shape.mesh, 2 * caps + along, around, false, true, [&](double s, double v) {
    const double row = s * (2 * caps + along);
    const double angle = 2 * M_PI * v;
    double u, back;  // angle along the bend; distance beyond its end, as an angle on the cap
    if (row < caps) {
      u = 0;
      back = -0.5 * M_PI * (1 - row / caps);
    } else if (row > caps + along) {
      u = kTubeSweep;
      back = 0.5 * M_PI * (row - caps - along) / caps;
    } else {
      u = kTubeSweep * (row - caps) / along;
      back = 0;
    }
    const D3 p = tube_point(kTubeBend, r * std::cos(back), u, angle);
    const double out = r * std::sin(back);  // along the bend's tangent (-sin u, cos u, 0)
    return D3{p.x - out * std::sin(u), p.y + out * std::cos(u), p.z};
  });
  return shape;
}

Shape make_ellipsoid() {
  Shape shape;
  shape.name = "ellipsoid";
  shape.mesh = CubeLattice(72, [](const D3& u) { return D3{0.6 * u.x, 0.4 * u.y, 0.25 * u.z}; }).mesh();
  return shape;
}

Shape make_freeform_bump() {
  Shape shape;
  shape.name = "freeform_bump";
  // Bumps (and one dent) on a sphere: centre direction, height, width.
  struct Bump {
    D3 d;
    double height, width2;
  };
  const Bump bumps[] = {{{0, 0, 1}, 0.35, 0.15},
                        {{0.8, 0, 0.6}, 0.25, 0.08},
                        {{-0.6, 0.8, 0}, 0.3, 0.2},
                        {{0, -0.6, -0.8}, -0.2, 0.25}};
  shape.mesh = CubeLattice(96, [&](const D3& u) {
    double radius = 0.5;
    for (const Bump& b : bumps) {
      const double dx = u.x - b.d.x, dy = u.y - b.d.y, dz = u.z - b.d.z;
      radius += 0.5 * b.height * std::exp(-(dx * dx + dy * dy + dz * dz) / b.width2);
    }
    return D3{radius * u.x, radius * u.y, radius * u.z};
  }).mesh();
  return shape;
}

std::vector<Shape> smooth_shapes() {
  return {make_torus(), make_sphere(), make_smooth_bent_tube(), make_ellipsoid(),
          make_freeform_bump()};
}

std::vector<LineSegment> sharp_segments(const Shape& shape) {
  std::vector<LineSegment> segments;
  for (const auto& curve : shape.sharp_curves)
    for (std::size_t i = 1; i < curve.size(); ++i) segments.push_back({curve[i - 1], curve[i]});
  return segments;
}

}  // namespace featurelines::tools
