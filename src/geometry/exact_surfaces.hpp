#pragma once
// Exact geometry of the analytic test surfaces (MODEL.md 7): a lift of points near the surface
// onto it, and the exact outward normal, mean curvature H = tr B (unit sphere: -2) and Gaussian
// curvature there. Used to measure errors of the discrete P2 surface and of solutions on it.
#include "common/types.hpp"

namespace vesicle {

/// Exact data at a point of the surface.
struct ExactSurfacePoint {
  Vec3 x;   ///< the lifted point, on the surface
  Vec3 nu;  ///< outward unit normal
  Real H;   ///< mean curvature tr B (B = -grad nu; negative for convex surfaces)
  Real K;   ///< Gaussian curvature
};

/// Ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 (a sphere when a = b = c).
class ExactEllipsoid {
 public:
  ExactEllipsoid(Real a, Real b, Real c);
  /// Lift of a point near the surface: D normalize(D^{-1} p), D = diag(a, b, c) (radial
  /// projection for the sphere; a smooth bijection from a neighbourhood onto the surface, the
  /// same map that places the P2 nodes of make_ellipsoid).
  ExactSurfacePoint lift(const Vec3& p) const;
  /// Exact area (Legendre's formula with incomplete elliptic integrals) and volume 4/3 pi abc.
  Real area() const;
  Real volume() const;

 private:
  Vec3 axes_;
};

/// Torus of major radius R and tube radius r around the z axis.
class ExactTorus {
 public:
  ExactTorus(Real R, Real r);
  /// Closest-point projection onto the torus (valid off the z axis and the tube's core circle).
  ExactSurfacePoint lift(const Vec3& p) const;
  Real area() const;    ///< 4 pi^2 R r
  Real volume() const;  ///< 2 pi^2 R r^2

 private:
  Real R_, r_;
};

}  // namespace vesicle
