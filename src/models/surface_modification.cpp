#include "models/surface_modification.hpp"

#include "fe/field_transfer.hpp"
#include "models/energies.hpp"

namespace vesicle {

void modify_surface(DiscreteSurface& surface, SurfaceFields& fields, const MeshChange& change) {
  const TriangleMesh& old_mesh = surface.mesh();
  auto p2 = [&](const VecX& f, int components) {
    return f.size() == 0 ? VecX() : transfer_p2(change, old_mesh, f, components);
  };
  SurfaceFields moved{
      p2(fields.phi, 1), p2(fields.mu, 1),
      p2(fields.u, 3),   fields.p.size() == 0 ? VecX() : transfer_p1(change, old_mesh, fields.p),
      p2(fields.H, 1),   p2(fields.Y, 3)};
  const Real phi_integral = fields.phi.size() == 0 ? 0.0 : integral(surface.geometry(), fields.phi);
  surface.replace({change.mesh, transfer_nodes(change, old_mesh, surface.geometry().nodes())});
  if (!change.is_refinement() && moved.phi.size() > 0) {
    moved.phi.array() +=
        (phi_integral - integral(surface.geometry(), moved.phi)) / surface.geometry().area();
  }
  fields = std::move(moved);
}

}  // namespace vesicle
