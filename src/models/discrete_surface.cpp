#include "models/discrete_surface.hpp"

namespace vesicle {

DiscreteSurface::DiscreteSurface(SurfaceMeshData data, const QuadratureRule& rule,
                                 ShapeOperatorMethod method)
    : method_(method),
      mesh_(std::make_unique<TriangleMesh>(std::move(data.mesh))),
      geometry_(std::make_unique<SurfaceGeometry>(*mesh_, std::move(data.nodes), rule)),
      coloring_(std::make_unique<ElementColoring>(*mesh_)) {}

const ShapeOperatorField& DiscreteSurface::shape_operator() const {
  if (!B_) {
    B_ = std::make_unique<ShapeOperatorField>(*geometry_, *coloring_, method_);
  } else if (!B_current_) {
    B_->update(*geometry_, *coloring_);
  }
  B_current_ = true;
  return *B_;
}

void DiscreteSurface::move_nodes(const Points& Y) {
  B_current_ = false;  // first: a move that throws may have changed the nodes already
  geometry_->move_nodes(Y);
}

void DiscreteSurface::set_nodes(Points nodes) {
  B_current_ = false;
  geometry_->set_nodes(std::move(nodes));
}

void DiscreteSurface::replace(SurfaceMeshData data) {
  auto mesh = std::make_unique<TriangleMesh>(std::move(data.mesh));
  auto geometry = std::make_unique<SurfaceGeometry>(*mesh, std::move(data.nodes),
                                                    geometry_->rule());
  auto coloring = std::make_unique<ElementColoring>(*mesh);
  // Nothing below throws: the old surface stays whole until the new one is complete.
  B_.reset();
  coloring_ = std::move(coloring);
  geometry_ = std::move(geometry);
  mesh_ = std::move(mesh);
  ++topology_revision_;
}

}  // namespace vesicle
