#pragma once
// The momentum and angular momentum of a velocity field on the surface. With gamma = 0
// both momenta are invariants of the continuous model (the forces are minus the gradient of a
// translation- and rotation-invariant energy); the discrete forces have a net force and torque
// of the size of the discretization error (tests/models/net_force_test.cpp).
#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// int u and int (x - x_c) x u, x_c = int x / |S| the centroid of the surface.
struct Momenta {
  Vec3 linear = Vec3::Zero();
  Vec3 angular = Vec3::Zero();
};

/// The centroid x_c = int x / |S| of the surface.
Vec3 centroid(const SurfaceGeometry& geometry);

/// The momenta as linear functionals of a component-blocked (P2)^3 field: the 3 n x 6 matrix C
/// (n P2 nodes) with momenta(u) = C^T u, columns int u_j (j = 0, 1, 2), then
/// int ((x - x_c) x u)_j, by the geometry's quadrature. The constraint matrix of the momentum
/// constraints of the flow step.
Eigen::MatrixXd momentum_functionals(const SurfaceGeometry& geometry);

/// The momenta of a component-blocked (P2)^3 field u: C^T u with C = momentum_functionals.
Momenta momenta(const SurfaceGeometry& geometry, const VecX& u);

}  // namespace vesicle
