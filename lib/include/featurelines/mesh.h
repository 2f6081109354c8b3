// The OpenMesh containers of the library's interface: the cloud that goes in, the lines
// that come out, and the names of the per-vertex data the lines carry.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace featurelines {

/// The input container: a point cloud as the vertices of an OpenMesh mesh (faces, if any,
/// are ignored; vertex normals are used only with NormalEstimation::input).
using PointCloudMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
/// The output container: the feature lines as vertices joined by edges, without faces.
/// Iterate with mesh.edges(); the halfedge circulators are not set up for faceless edges.
using LineMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

/// Named vertex properties of the lines (OpenMesh::getProperty<VertexHandle, T>):
/// the segment a line vertex represents (int; -1 for a corner made by close_gaps).
inline constexpr const char* kLineSegmentProperty = "v:segment";
/// The crease angle at a line vertex (float, degrees between the normals of the smooth
/// patches on its two sides), where the pipeline measures it.
inline constexpr const char* kLineCreaseAngleProperty = "v:crease_angle";

}  // namespace featurelines
