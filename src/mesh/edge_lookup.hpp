#pragma once
// The edge of a TriangleMesh joining two given vertices, by hash: what the mesh modifications
// (MODEL.md 8) use to tell which edges of a new mesh were edges of the old one.
#include <cstdint>
#include <unordered_map>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// One key per unordered vertex pair.
inline std::uint64_t edge_key(Index a, Index b) {
  const auto lo = static_cast<std::uint64_t>(a < b ? a : b);
  const auto hi = static_cast<std::uint64_t>(a < b ? b : a);
  return lo << 32 | hi;
}

/// Edge indices of a mesh by their vertex pair. Keeps no reference to the mesh.
class EdgeLookup {
 public:
  explicit EdgeLookup(const TriangleMesh& mesh) {
    index_.reserve(mesh.n_edges());
    for (Index e = 0; e < mesh.n_edges(); ++e)
      index_[edge_key(mesh.edge(e)[0], mesh.edge(e)[1])] = e;
  }
  /// The edge joining vertices a and b, or -1 if there is none.
  Index find(Index a, Index b) const {
    const auto it = index_.find(edge_key(a, b));
    return it == index_.end() ? -1 : it->second;
  }

 private:
  std::unordered_map<std::uint64_t, Index> index_;
};

}  // namespace vesicle
