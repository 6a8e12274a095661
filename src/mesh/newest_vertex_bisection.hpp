#pragma once
// Conforming local refinement and coarsening of a closed triangulation by newest-vertex bisection
// (MODEL.md 8), with the refinement history that coarsening undoes.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/mesh_change.hpp"

namespace vesicle {

/// The forest of bisections over a base mesh and its conforming leaf mesh.
///
/// Every element has a refinement edge; bisecting it joins the edge's midpoint (the new, "newest"
/// vertex) to the opposite vertex, and each child's refinement edge is the one opposite the newest
/// vertex. An element is bisected only together with the neighbour across its refinement edge,
/// whose refinement edge must be the same edge (the neighbour is bisected first, recursively, until
/// it is), so every leaf mesh is conforming: no hanging nodes, and each bisected edge's midpoint
/// has the four children of the two elements around it. Two bisections halve the element size:
/// generation 2L is the size of an L-times uniformly refined base mesh (for an icosphere of level
/// l, the icosphere of level l + L). The base triangles' refinement edges pair them up
/// (matching_refinement_edges), the condition under which this holds.
///
/// Numbering, so that coarsening everything back gives the base mesh bitwise (if nothing was
/// swapped): vertices are the base vertices, then the new ones in order of creation (removing a
/// vertex shifts the later ones down); triangles are the leaves in depth-first order over the roots
/// (a base triangle that is a leaf keeps its vertex order; a child's vertex order starts at its
/// newest vertex).
class NewestVertexBisection {
 public:
  /// base: a closed surface mesh, never coarsened below. vertices: its vertex positions (row v =
  /// vertex v; at least n_vertices rows, e.g. all P2 nodes), used once to choose refinement edges.
  NewestVertexBisection(TriangleMesh base, const Points& vertices);

  /// The current (leaf) mesh.
  const TriangleMesh& mesh() const { return mesh_; }
  /// Number of bisections between triangle t of mesh() and its base triangle (for a triangle made
  /// by a swap, the smaller generation of the swapped pair).
  int generation(Index t) const { return generation_of(t); }

  /// Bisects every marked triangle of mesh() once, and whatever conformity requires. Throws
  /// vesicle::Error for an index outside [0, mesh().n_triangles()).
  MeshChange refine(const std::vector<Index>& marked);
  /// Undoes bisections whose four children are all marked (and, repeatedly, those whose children
  /// have all become marked parents of a generation above min_generation), never below the base
  /// mesh. Throws like refine().
  MeshChange coarsen(const std::vector<Index>& marked, int min_generation = 0);
  /// Swaps edges of mesh() as vesicle::swap_edges does (same checks and node origins; vertices:
  /// the current vertex positions). The new pair of each swap becomes a pair of roots of the
  /// forest, sharing the new edge as their refinement edge: the ancestors of the old pair can no
  /// longer be coarsened, everything else can. The triangles are renumbered (depth-first order,
  /// the new roots last).
  MeshChange swap_edges(const std::vector<Index>& edges, const Points& vertices);

  /// The whole forest as integers (what a checkpoint stores): from_history() gives back an object
  /// that behaves bitwise as this one under every later operation.
  std::vector<std::int64_t> history() const;
  /// The forest of history(). Throws vesicle::Error if the record is not one history() wrote
  /// (sizes, indices out of range, a leaf mesh that is not a closed surface); `what` names the
  /// record in the message.
  static NewestVertexBisection from_history(const std::vector<std::int64_t>& history,
                                            const std::string& what);

 private:
  NewestVertexBisection() = default;
  using Triangle = TriangleMesh::Triangle;
  struct Element {
    Triangle v;       // v[0] opposite the refinement edge (v[1], v[2]); counter-clockwise
    Triangle mesh_v;  // the same vertices in the order of the mesh (a base triangle keeps its own)
    Index parent = -1;
    std::array<Index, 2> children{-1, -1};  // -1 once replaced by a swap
    int generation = 0;
    bool bisected = false;
    bool alive = true;  // false once coarsened away or swapped
    bool is_leaf() const { return !bisected; }
  };
  int generation_of(Index t) const { return elements_[leaves_[t]].generation; }
  std::vector<bool> marked_leaves(const std::vector<Index>& marked, const char* operation) const;
  void rebuild_mesh();

  Index n_base_vertices_ = 0;
  std::vector<Element> elements_;
  std::vector<Index> roots_;  // the base triangles in order, then the pairs made by swaps
  std::unordered_map<std::uint64_t, Index> midpoints_;  // bisected edge -> its midpoint vertex
  Index n_vertices_ = 0;
  std::vector<Index> leaves_;  // triangle t of mesh_ is element leaves_[t]
  TriangleMesh mesh_;
};

}  // namespace vesicle
