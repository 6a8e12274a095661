#include "mesh/ellipsoid.hpp"

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {

SurfaceMeshData make_ellipsoid(int level, Real a, Real b, Real c) {
  VESICLE_CHECK(level >= 0, "ellipsoid level must be >= 0, got " << level);
  const Real semi_axes[3] = {a, b, c};
  const char* names[3] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    VESICLE_CHECK(
        std::isfinite(semi_axes[k]) && semi_axes[k] > 0.0,
        "ellipsoid semi-axis " << names[k] << " must be finite and > 0, got " << semi_axes[k]);
  }
  SurfaceMeshData data = make_icosphere(level, 1.0);
  data.nodes.col(0) *= a;
  data.nodes.col(1) *= b;
  data.nodes.col(2) *= c;
  return data;
}

namespace {

// Area of the spheroid with semi-axis r along its symmetry axis and 1 across it.
Real spheroid_area(Real r) {
  const Real pi = std::numbers::pi;
  if (r > 1.0) {
    const Real e = std::sqrt(1.0 - 1.0 / (r * r));
    return 2.0 * pi * (1.0 + r * std::asin(e) / e);
  }
  if (r < 1.0) {
    const Real e = std::sqrt(1.0 - r * r);
    return 2.0 * pi * (1.0 + r * r * std::atanh(e) / e);
  }
  return 4.0 * pi;
}

Real spheroid_reduced_volume(Real r) {
  return reduced_volume(4.0 / 3.0 * std::numbers::pi * r, spheroid_area(r));
}

}  // namespace

Vec3 spheroid_semi_axes(Real v, SpheroidShape shape) {
  VESICLE_CHECK(std::isfinite(v) && v > 0.0 && v <= 1.0,
                "a spheroid's reduced volume must be in (0, 1], got " << v);
  if (v == 1.0) return Vec3::Ones();
  // v falls monotonically from 1 as the aspect ratio r = a/b moves away from 1, on either side.
  const Real far = shape == SpheroidShape::prolate ? 1e6 : 1e-6;
  VESICLE_CHECK(spheroid_reduced_volume(far) < v,
                "a spheroid's reduced volume must be above " << spheroid_reduced_volume(far)
                                                             << " (aspect ratio 1e6), got " << v);
  Real near_one = 0.0, far_log = std::log(far);  // bisection on log r
  for (int it = 0; it < 200; ++it) {
    const Real mid = 0.5 * (near_one + far_log);
    (spheroid_reduced_volume(std::exp(mid)) > v ? near_one : far_log) = mid;
  }
  const Real r = std::exp(0.5 * (near_one + far_log));
  const Real b = std::sqrt(4.0 * std::numbers::pi / spheroid_area(r));
  return {r * b, b, b};
}

}  // namespace vesicle
