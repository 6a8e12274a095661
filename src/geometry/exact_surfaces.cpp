#include "geometry/exact_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.hpp"

namespace vesicle {

ExactEllipsoid::ExactEllipsoid(Real a, Real b, Real c) : axes_(a, b, c) {
  VESICLE_CHECK(a > 0 && b > 0 && c > 0,
                "ellipsoid semi-axes must be > 0, got (" << a << ", " << b << ", " << c << ")");
}

ExactSurfacePoint ExactEllipsoid::lift(const Vec3& p) const {
  // As the level set F = sum x_i^2 / a_i^2 - 1: nu = grad F / |grad F|,
  // div nu = (Lap F - nu^T Hess F nu) / |grad F| = -H; K = (nu^T adj(Hess F) nu) / |grad F|^2.
  const Vec3 inv2 = axes_.cwiseProduct(axes_).cwiseInverse();
  const Vec3 x = axes_.cwiseProduct(p.cwiseQuotient(axes_).normalized());
  const Vec3 gradF = 2.0 * inv2.cwiseProduct(x);
  const Real norm = gradF.norm();
  const Vec3 nu = gradF / norm;
  const Real lapF = 2.0 * inv2.sum();
  const Real nHn = 2.0 * nu.cwiseProduct(nu).dot(inv2);
  const Real H = -(lapF - nHn) / norm;
  const Real a2 = axes_[0] * axes_[0], b2 = axes_[1] * axes_[1], c2 = axes_[2] * axes_[2];
  const Real s = x[0] * x[0] / (a2 * a2) + x[1] * x[1] / (b2 * b2) + x[2] * x[2] / (c2 * c2);
  const Real K = 1.0 / (a2 * b2 * c2 * s * s);
  return {x, nu, H, K};
}

Real ExactEllipsoid::volume() const {
  return 4.0 / 3.0 * std::numbers::pi * axes_[0] * axes_[1] * axes_[2];
}

Real ExactEllipsoid::area() const {
  Vec3 s = axes_;
  std::sort(s.data(), s.data() + 3, std::greater<>());
  const Real a = s[0], b = s[1], c = s[2];
  const Real pi = std::numbers::pi;
  if (a - c < 1e-14 * a) return 4.0 * pi * a * a;
  const Real phi = std::acos(c / a);
  const Real k = std::sqrt(a * a * (b * b - c * c) / (b * b * (a * a - c * c)));
  const Real sin_phi = std::sin(phi), cos_phi = std::cos(phi);
  return 2.0 * pi * c * c +
         2.0 * pi * a * b / sin_phi *
             (std::ellint_2(k, phi) * sin_phi * sin_phi + std::ellint_1(k, phi) * cos_phi * cos_phi);
}

ExactTorus::ExactTorus(Real R, Real r) : R_(R), r_(r) {
  VESICLE_CHECK(0 < r && r < R, "torus radii must satisfy 0 < r < R, got R = " << R << ", r = " << r);
}

ExactSurfacePoint ExactTorus::lift(const Vec3& p) const {
  const Vec3 radial = Vec3(p.x(), p.y(), 0.0).normalized();
  const Vec3 core = R_ * radial;  // nearest point of the tube's core circle
  const Vec3 nu = (p - core).normalized();
  const Vec3 x = core + r_ * nu;
  // cos(phi) = nu . radial; principal curvatures 1/r and cos(phi)/(R + r cos(phi)) (outward).
  const Real cos_phi = nu.dot(radial);
  const Real k_tube = 1.0 / r_;
  const Real k_ring = cos_phi / (R_ + r_ * cos_phi);
  return {x, nu, -(k_tube + k_ring), k_tube * k_ring};
}

Real ExactTorus::area() const { return 4.0 * std::numbers::pi * std::numbers::pi * R_ * r_; }
Real ExactTorus::volume() const {
  return 2.0 * std::numbers::pi * std::numbers::pi * R_ * r_ * r_;
}

}  // namespace vesicle
