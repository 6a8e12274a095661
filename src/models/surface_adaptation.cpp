#include "models/surface_adaptation.hpp"

#include <utility>

#include "common/error.hpp"
#include "models/surface_flow_step.hpp"
#include "models/surface_modification.hpp"

namespace vesicle {

namespace {

MarkingParameters from_base(MarkingParameters marking) {
  marking.base_generation = 0;
  return marking;
}

// An interface element has left the band when it is this much coarser than the spacing: the
// band's own elements, stretched a little by the node motion, would otherwise call for an
// adaptation at every step (measured: every step from 84 to 124 in a phi0 run at eps 0.02).
constexpr Real kOutsideBand = 1.5;

// adapt() passes; two reach the fixed point in the tests (surface_adaptation_test.cpp).
constexpr int max_passes = 4;

bool same_triangles(const TriangleMesh& a, const TriangleMesh& b) {
  return a.n_vertices() == b.n_vertices() && a.triangles() == b.triangles();
}

}  // namespace

SurfaceAdaptation::SurfaceAdaptation(const DiscreteSurface& surface, MarkingParameters marking)
    : marking_(from_base(marking)), bisection_(surface.mesh(), surface.geometry().nodes()) {}

SurfaceAdaptation::SurfaceAdaptation(NewestVertexBisection bisection,
                                     const DiscreteSurface& surface, MarkingParameters marking,
                                     const std::string& what)
    : marking_(from_base(marking)), bisection_(std::move(bisection)) {
  VESICLE_CHECK(same_triangles(bisection_.mesh(), surface.mesh()),
                what << ": the bisection history's mesh (" << bisection_.mesh().n_triangles()
                     << " triangles) is not the surface's (" << surface.mesh().n_triangles()
                     << " triangles)");
}

std::vector<int> SurfaceAdaptation::generations() const {
  std::vector<int> g(bisection_.mesh().n_triangles());
  for (Index t = 0; t < bisection_.mesh().n_triangles(); ++t) g[t] = bisection_.generation(t);
  return g;
}

template <typename Operation>
void SurfaceAdaptation::apply(DiscreteSurface& surface, SurfaceFields& fields,
                              Operation operation) {
  // If the surface refuses the change (a degenerate element), the history goes back with it.
  NewestVertexBisection before = bisection_;
  const MeshChange change = operation();
  if (change.mesh.triangles() == surface.mesh().triangles()) return;
  try {
    modify_surface(surface, fields, change);
  } catch (const Error&) {
    bisection_ = std::move(before);
    throw;
  }
}

AdaptationMarks SurfaceAdaptation::marks(const DiscreteSurface& surface, const VecX& phi) const {
  return mark_adaptation(surface, phi, generations(), marking_);
}

int SurfaceAdaptation::refine_rounds(DiscreteSurface& surface, SurfaceFields& fields) {
  // Each round bisects the marked elements once; the generation bound ends the loop.
  int rounds = 0;
  for (;;) {
    const AdaptationMarks m = marks(surface, fields.phi);
    if (m.refine.empty()) return rounds;
    apply(surface, fields, [&] { return bisection_.refine(m.refine); });
    ++rounds;
  }
}

void SurfaceAdaptation::coarsen_and_refine(DiscreteSurface& surface, SurfaceFields& fields,
                                           AdaptationReport& report) {
  // Coarsening first, a generation per round (the marks see one level), then the refinement of
  // what it took from the band. Refined band elements have a narrower buffer than the coarse ones
  // that were marked, so a second pass can coarsen again: repeat until a pass changes nothing.
  for (int pass = 0; pass < max_passes; ++pass) {
    const Index before_pass = surface.mesh().n_triangles();
    for (;;) {
      const Index before = surface.mesh().n_triangles();
      const AdaptationMarks m = marks(surface, fields.phi);
      if (m.coarsen.empty()) break;
      apply(surface, fields,
            [&] { return bisection_.coarsen(m.coarsen, marking_.base_generation); });
      if (surface.mesh().n_triangles() == before) break;
    }
    const bool coarsened = surface.mesh().n_triangles() != before_pass;
    report.coarsened += before_pass - surface.mesh().n_triangles();
    const int rounds = refine_rounds(surface, fields);
    report.bisection_rounds += rounds;
    if (!coarsened && rounds == 0) break;
  }
}

AdaptationReport SurfaceAdaptation::refine(DiscreteSurface& surface, SurfaceFields& fields) {
  AdaptationReport report;
  report.triangles_before = surface.mesh().n_triangles();
  coarsen_and_refine(surface, fields, report);
  report.triangles_after = surface.mesh().n_triangles();
  return report;
}

AdaptationReport SurfaceAdaptation::adapt(DiscreteSurface& surface, SurfaceFields& fields) {
  AdaptationReport report;
  report.triangles_before = surface.mesh().n_triangles();
  coarsen_and_refine(surface, fields, report);
  const AdaptationMarks last = marks(surface, fields.phi);
  if (!last.swap.empty()) {
    apply(surface, fields,
          [&] { return bisection_.swap_edges(last.swap, surface.geometry().nodes()); });
    report.swapped = static_cast<Index>(last.swap.size());
  }
  report.triangles_after = surface.mesh().n_triangles();
  if (report.changed() && fields.H.size() > 0) fields.H = discrete_mean_curvature(surface);
  return report;
}

bool SurfaceAdaptation::interface_outside_band(const DiscreteSurface& surface,
                                               const VecX& phi) const {
  const TriangleMesh& mesh = surface.mesh();
  const std::vector<bool> interface = interface_band(mesh, phi, marking_.delta, 0);
  const std::vector<Real> h = element_sizes(mesh, surface.geometry().nodes());
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    if (interface[t] && h[t] > kOutsideBand * marking_.interface_h &&
        bisection_.generation(t) < marking_.max_generation) {
      return true;
    }
  }
  return false;
}

}  // namespace vesicle
