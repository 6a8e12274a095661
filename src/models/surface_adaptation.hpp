#pragma once
// Adaptation of S_h to the fields on it (MODEL.md 8): the marking rule applied through
// newest-vertex bisection, coarsening and edge swaps, with the fields carried across. What a
// time loop calls between two steps; it owns the refinement history that coarsening undoes.
#include <string>
#include <vector>

#include "mesh/newest_vertex_bisection.hpp"
#include "models/adaptation_marking.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

/// What one adapt() or refine_to_band() changed.
struct AdaptationReport {
  int bisection_rounds = 0;  ///< refine() calls until nothing was marked
  Index coarsened = 0;       ///< triangles removed by coarsening
  Index swapped = 0;         ///< edges swapped
  Index triangles_before = 0;
  Index triangles_after = 0;
  bool changed() const { return bisection_rounds > 0 || coarsened > 0 || swapped > 0; }
};

class SurfaceAdaptation {
 public:
  /// The surface's current mesh is the base mesh, never coarsened below (base_generation of
  /// `marking` is ignored: it is 0 here). Throws like mark_adaptation for bad parameters.
  SurfaceAdaptation(const DiscreteSurface& surface, MarkingParameters marking);
  /// Continues a history (NewestVertexBisection::from_history of a checkpoint's record); its leaf
  /// mesh must be the surface's current mesh. Throws vesicle::Error naming `what` otherwise.
  SurfaceAdaptation(NewestVertexBisection bisection, const DiscreteSurface& surface,
                    MarkingParameters marking, const std::string& what);

  /// One adaptation: coarsen until nothing more can be, then refine until nothing is marked
  /// (repeated until that changes nothing), then swap the marked edges; each change goes through modify_surface. After any change H is the
  /// curvature identity's on the new surface (discrete_mean_curvature): the H carried across is
  /// that of the old mesh, and stepping from it would jolt the nodes (MODEL.md 8,
  /// tests/time/modification_jolt_test.cpp). Throws like modify_surface.
  AdaptationReport adapt(DiscreteSurface& surface, SurfaceFields& fields);
  /// adapt() without the swaps and without changing H: for the initial mesh, whose fields are
  /// set afresh from the initial conditions on the new nodes.
  AdaptationReport refine(DiscreteSurface& surface, SurfaceFields& fields);
  /// True if an element of the interface itself (a P2 node with |phi| < 1 - delta, no buffer)
  /// below max_generation has h_T above 1.5 interface_h: the interface has left the refined
  /// band, so adapt now.
  bool interface_outside_band(const DiscreteSurface& surface, const VecX& phi) const;

  const NewestVertexBisection& bisection() const { return bisection_; }
  const MarkingParameters& marking() const { return marking_; }
  /// The generation of every triangle of the current mesh.
  std::vector<int> generations() const;

 private:
  AdaptationMarks marks(const DiscreteSurface& surface, const VecX& phi) const;
  int refine_rounds(DiscreteSurface& surface, SurfaceFields& fields);
  void coarsen_and_refine(DiscreteSurface& surface, SurfaceFields& fields,
                          AdaptationReport& report);
  /// Runs operation (a change of bisection_) and applies its MeshChange, unless the mesh is the
  /// same (a coarsening whose marks undo nothing).
  template <typename Operation>
  void apply(DiscreteSurface& surface, SurfaceFields& fields, Operation operation);

  MarkingParameters marking_;
  NewestVertexBisection bisection_;
};

}  // namespace vesicle
