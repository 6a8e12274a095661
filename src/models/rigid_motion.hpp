#pragma once
// Rigid-body motions of the surface: the momentum and angular momentum of a velocity field, and
// the rigid velocity U + omega x (x - x_c) that carries given amounts of both. With gamma = 0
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

/// The momenta of a component-blocked (P2)^3 field u, by the geometry's quadrature.
Momenta momenta(const SurfaceGeometry& geometry, const VecX& u);

/// A rigid velocity field v(x) = U + omega x (x - centre).
struct RigidVelocity {
  Vec3 U = Vec3::Zero(), omega = Vec3::Zero(), centre = Vec3::Zero();
  Vec3 at(const Vec3& x) const { return U + omega.cross(x - centre); }
};

/// The rigid velocity whose momenta are `m`: U = m.linear / |S| and omega = I^{-1} m.angular,
/// I = int |r|^2 Id - r r^T (r = x - x_c) the inertia tensor of the surface. Its nodal P2
/// interpolant has exactly these momenta: a linear function of x is exact on the P2 surface.
RigidVelocity rigid_velocity(const SurfaceGeometry& geometry, const Momenta& m);

}  // namespace vesicle
