#pragma once
// The discrete surface S_h of MODEL.md 3.1 as one object: the triangulation, the P2
// isoparametric map (node positions and the per-quadrature-point geometry), the element
// colouring of the triangulation and the shape operator B_h of the model terms. The name is the
// mathematical one (Dziuk and Elliott's "discrete surface" Gamma_h): everything here is a
// property of S_h, and everything else (fields, DoF layouts, system patterns, factorizations) is
// built on it. It is the one place that changes when the surface changes: by a node move (every
// time step, the pre-relaxation) or by a change of topology (the mesh modification of MODEL.md 8).
#include <cstdint>
#include <memory>

#include "assembly/element_coloring.hpp"
#include "fe/quadrature.hpp"
#include "geometry/surface_geometry.hpp"
#include "models/model_parameters.hpp"
#include "models/shape_operator.hpp"

namespace vesicle {

/// Owns the TriangleMesh, its SurfaceGeometry (node positions and cached geometry), its
/// ElementColoring and B_h (ShapeOperatorField), and keeps them consistent:
///  - move_nodes()/set_nodes() move the surface on the same connectivity: the geometry is
///    recomputed at once, B_h on its next use (shape_operator()), so moves after which nobody
///    reads B_h (the pre-relaxation's iterations) do not pay for its L2 projection;
///  - replace() changes the topology: new mesh and nodes, new colouring, new B_h, and the
///    topology revision goes up by one.
/// Whatever is derived from the connectivity alone (DoF spaces, BlockLayouts, SystemMatrix
/// patterns, the solvers' symbolic analyses) is rebuilt by its owner when topology_revision()
/// differs from the revision it was built for, and only then.
///
/// The mesh keeps its address between two replace() calls; references to mesh(), geometry(),
/// coloring() and shape_operator() are invalidated by replace(). Neither copyable nor movable
/// (the geometry points to the mesh, the steps point to this object).
class DiscreteSurface {
 public:
  /// data: connectivity and P2 node positions. rule: the quadrature rule of every form (must
  /// outlive this object; triangle_quadrature() returns static rules). Throws vesicle::Error if
  /// an element is degenerate (SurfaceGeometry).
  DiscreteSurface(SurfaceMeshData data, const QuadratureRule& rule, ShapeOperatorMethod method);
  DiscreteSurface(const DiscreteSurface&) = delete;
  DiscreteSurface& operator=(const DiscreteSurface&) = delete;

  const TriangleMesh& mesh() const { return *mesh_; }
  const SurfaceGeometry& geometry() const { return *geometry_; }
  const ElementColoring& coloring() const { return *coloring_; }
  /// B_h of the current nodes, computed here on first use after a move or a replace().
  const ShapeOperatorField& shape_operator() const;
  /// Starts at 0; +1 on every replace(), unchanged by node moves.
  std::uint64_t topology_revision() const { return topology_revision_; }

  /// X <- X + Y for every P2 node (Y: one row per node). Throws like SurfaceGeometry::move_nodes.
  void move_nodes(const Points& Y);
  /// X <- nodes (one row per P2 node). Throws like SurfaceGeometry::set_nodes.
  void set_nodes(Points nodes);
  /// A new triangulation with its P2 nodes: the entry point of refinement, coarsening and edge
  /// swaps. Throws vesicle::Error if an element of the new surface is degenerate; the surface
  /// is then unchanged.
  void replace(SurfaceMeshData data);

 private:
  ShapeOperatorMethod method_;
  std::unique_ptr<TriangleMesh> mesh_;
  std::unique_ptr<SurfaceGeometry> geometry_;
  std::unique_ptr<ElementColoring> coloring_;
  // B_h is a cache of the geometry: null until first used on this topology (then built afresh),
  // stale after a move (then updated, keeping its projection's symbolic analysis).
  mutable std::unique_ptr<ShapeOperatorField> B_;
  mutable bool B_current_ = false;
  std::uint64_t topology_revision_ = 0;
};

}  // namespace vesicle
