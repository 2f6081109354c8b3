// Basic value types shared by every stage of the feature-line pipeline.
#pragma once

#include <OpenMesh/Core/Geometry/VectorT.hh>
#include <OpenMesh/Core/Utils/Property.hh>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

// OpenMesh's meshes carry Vec2f (texture coordinates) and Vec3f (points, normals)
// properties, and GCC 12 reports -Wmaybe-uninitialized inside their PropertyT<>::push_back
// (Property.hh, a system header) in every translation unit that instantiates them. They are
// instantiated once, in the library (lib/src/internal/openmesh_instances.cpp), so no build
// of ours or of a user's shows the warning.
extern template class OpenMesh::PropertyT<OpenMesh::Vec2f>;
extern template class OpenMesh::PropertyT<OpenMesh::Vec3f>;

namespace featurelines {

/// A point or direction in 3D. OpenMesh's vector, so no conversion at the API.
using Vec3 = OpenMesh::Vec3f;

/// Index of a point, a segment or a graph vertex. 32 bits: 4G points is far beyond a scan.
using Index = std::uint32_t;

/// A read-only view of a contiguous run of indices (C++17 has no std::span).
struct IndexRange {
  const Index* first = nullptr;
  const Index* last = nullptr;
  const Index* begin() const { return first; }
  const Index* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
  bool empty() const { return first == last; }
  Index operator[](std::size_t i) const { return first[i]; }
};

/// Many short index lists in two flat arrays (compressed sparse rows): list i is
/// items[offsets[i] .. offsets[i+1]). A million points do not become a million vectors.
struct IndexLists {
  std::vector<Index> offsets{0};
  std::vector<Index> items;

  std::size_t size() const { return offsets.size() - 1; }
  IndexRange operator[](std::size_t i) const {
    return {items.data() + offsets[i], items.data() + offsets[i + 1]};
  }
  /// Appends one list (the lists are built in order).
  template <class It>
  void append(It b, It e) {
    items.insert(items.end(), b, e);
    offsets.push_back(static_cast<Index>(items.size()));
  }
};

/// Progress: called with a fraction in [0,1] and the name of the running step. Returning
/// false cancels the run (the call then throws Cancelled, see errors.h).
using Progress = std::function<bool(double fraction, const char* step)>;

/// An undirected edge (a < b by convention where a list of edges is returned).
using Edge = std::pair<Index, Index>;

}  // namespace featurelines
