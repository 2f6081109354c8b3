// CAD-like test shapes with exact sharp edges, made by the project itself.
#pragma once

#include "featurelines/tools/sampling.h"

#include <string>
#include <vector>

namespace featurelines::tools {

/// A shape: its surface as triangles, and its true sharp curves as polylines (a closed
/// curve repeats its first point at the end).
struct Shape {
  std::string name;
  TriangleMesh mesh;
  std::vector<std::vector<Vec3>> sharp_curves;
};

/// Axis-aligned cube of edge `size`, centred at the origin: 12 sharp edges.
Shape make_cube(double size = 1.0);
/// A stepped block: a box with a step cut along one side (all edges sharp).
Shape make_stepped_block();
/// A cylinder (radius 0.5, height 1) with a coaxial through hole (radius 0.2): four
/// circular rims.
Shape make_cylinder_with_hole();
/// A plain closed cylinder (radius 0.5, height 1): two circular rims.
Shape make_cylinder();
/// A box whose top edges on one side are rounded (a fillet, no sharp edge there) and sharp
/// elsewhere.
Shape make_rounded_and_sharp_part();
/// A "roof": two planes meeting at a shallow crease of `crease_degrees` (20-30), as a
/// closed thin slab whose other edges are sharp too.
Shape make_shallow_crease(double crease_degrees = 25.0);

/// Like the seed paper's phone (Table 1): a 0.5 x 1.0 x 0.12 slab with filleted vertical
/// edges (no crease) and a keypad of 13 raised rectangular keys on its flat top.
Shape make_phone();
/// Like the seed paper's pump (Table 1): a 1.2 x 0.8 x 0.6 block with two vertical through
/// bores of radius 0.15: 12 straight edges and 4 circular rims.
Shape make_pump_housing();

/// All of the above but the phone and the pump housing, in a fixed order (the prismatic
/// shapes).
std::vector<Shape> all_shapes();

// Curved shapes (issue 11): creases between curved patches, and smooth surfaces with no
// crease at all, on which a feature-line detector must draw nothing.

/// A box 1.2 x 0.8 x 0.6 whose four long edges (along z) are fillets of radius `fillet`:
/// the sharp curves are the two cap outlines; the eight fillet rims are not creases.
Shape make_filleted_box(double fillet = 0.12);
/// A hollow tube (outer radius 0.15, inner 0.1) bent through 180 degrees about a circle of
/// radius 0.6, closed by two flat annular ends: four sharp circular rims.
Shape make_bent_tube_with_rims();
/// A sphere cut by sharp ridges: the intersection of six balls of radius 1 whose spheres
/// pass through (+-0.5, 0, 0), (0, +-0.5, 0), (0, 0, +-0.5); a "curved cube" whose 12
/// ridges meet at about 41 degrees between curved faces.
Shape make_ridged_sphere();
/// The shapes with creases between curved patches, in a fixed order.
std::vector<Shape> curved_shapes();

/// A torus (major radius 0.5, minor 0.2): no sharp curve.
Shape make_torus();
/// A sphere of radius 0.5: no sharp curve.
Shape make_sphere();
/// A capsule (tube radius 0.15, hemispherical ends) bent through 180 degrees about a
/// circle of radius 0.6: no sharp curve.
Shape make_smooth_bent_tube();
/// An ellipsoid with semi-axes 0.6, 0.4, 0.25: no sharp curve.
Shape make_ellipsoid();
/// A closed freeform surface: a sphere of radius 0.5 with three smooth Gaussian bumps and
/// a dent (radius of curvature down to about 0.1): no sharp curve.
Shape make_freeform_bump();
/// The smooth controls, in a fixed order.
std::vector<Shape> smooth_shapes();

/// The segments of the sharp curves.
std::vector<LineSegment> sharp_segments(const Shape& shape);

}  // namespace featurelines::tools
