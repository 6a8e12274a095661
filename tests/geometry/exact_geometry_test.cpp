// The P2 surface against the exact sphere, ellipsoid and torus (MODEL.md 7): area, volume,
// Gauss-Bonnet, mean and Gaussian curvature, with observed orders.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "common/observed_order.hpp"
#include "geometry/exact_surfaces.hpp"
#include "geometry/surface_geometry.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/torus.hpp"

namespace vesicle {
namespace {

struct Errors {
  Real h, area, volume, gauss_bonnet, H, K;
};

template <class Exact>
Errors errors(const SurfaceMeshData& d, const Exact& exact, Real euler_integral) {
  const SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(10));
  Real int_K = 0, H2 = 0, K2 = 0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const auto& g = geometry.at(t, q);
      const ExactSurfacePoint p = exact.lift(g.x);
      int_K += g.K * g.JxW;
      H2 += std::pow(g.H - p.H, 2) * g.JxW;
      K2 += std::pow(g.K - p.K, 2) * g.JxW;
    }
  }
  return {mesh_quality(d.mesh, d.nodes).max_edge_length, std::abs(geometry.area() - exact.area()),
          std::abs(geometry.volume() - exact.volume()), std::abs(int_K - euler_integral),
          std::sqrt(H2), std::sqrt(K2)};
}

struct Orders {
  Real area, volume, gauss_bonnet, H, K;
};

Orders study(const char* name, const std::function<Errors(int)>& at_level, int first, int last) {
  std::vector<Real> h, area, volume, gb, H, K;
  for (int level = first; level <= last; ++level) {
    const Errors e = at_level(level);
    std::printf("%s %d h %.4e area %.3e volume %.3e |int K - 2 pi chi| %.3e ||H_h - H|| %.3e "
                "||K_h - K|| %.3e\n",
                name, level, e.h, e.area, e.volume, e.gauss_bonnet, e.H, e.K);
    h.push_back(e.h);
    area.push_back(e.area);
    volume.push_back(e.volume);
    gb.push_back(e.gauss_bonnet);
    H.push_back(e.H);
    K.push_back(e.K);
  }
  const Orders o{observed_orders(h, area).back(), observed_orders(h, volume).back(),
                 observed_orders(h, gb).back(), observed_orders(h, H).back(),
                 observed_orders(h, K).back()};
  std::printf("%s orders: area %.2f volume %.2f Gauss-Bonnet %.2f H %.2f K %.2f\n", name, o.area,
              o.volume, o.gauss_bonnet, o.H, o.K);
  return o;
}

constexpr Real four_pi = 4 * std::numbers::pi;

TEST(ExactGeometry, Ellipsoid) {
  const ExactEllipsoid exact(1.2, 1.0, 0.8);
  const Orders o = study("ellipsoid", [&](int level) {
    return errors(make_ellipsoid(level, 1.2, 1.0, 0.8), exact, four_pi);
  }, 1, 4);
  // Isoparametric P2: area and volume O(h^4); curvatures from second derivatives O(h) in
  // general, O(h^2) here because the edge nodes are images of the arc midpoints.
  EXPECT_GT(o.area, 3.5);
  EXPECT_GT(o.volume, 3.5);
  EXPECT_GT(o.H, 1.8);
  EXPECT_GT(o.K, 1.8);
  EXPECT_GT(o.gauss_bonnet, 1.8);
}

// spheroid_semi_axes against Legendre's area formula (an independent closed form) and the P2
// surface of make_ellipsoid: area 4 pi and the requested reduced volume.
TEST(ExactGeometry, SpheroidOfGivenReducedVolume) {
  for (const SpheroidShape shape : {SpheroidShape::prolate, SpheroidShape::oblate}) {
    for (const Real v : {0.7, 0.9, 0.95, 0.999}) {
      const Vec3 axes = spheroid_semi_axes(v, shape);
      const ExactEllipsoid exact(axes[0], axes[1], axes[2]);
      EXPECT_NEAR(exact.area(), four_pi, 1e-12) << v;
      EXPECT_NEAR(reduced_volume(exact.volume(), exact.area()), v, 1e-12) << v;
      const SurfaceMeshData d = make_ellipsoid(4, axes[0], axes[1], axes[2]);
      const SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(8));
      EXPECT_NEAR(reduced_volume(geometry.volume(), geometry.area()), v, 1e-5) << v;
    }
  }
}

TEST(ExactGeometry, Torus) {
  const ExactTorus exact(1.0, 0.4);
  const Orders o = study("torus", [&](int level) {
    const int n = 12 << (level - 1);
    return errors(make_torus(1.0, 0.4, 2 * n, n), exact, 0.0);
  }, 1, 4);
  EXPECT_GT(o.area, 3.5);
  EXPECT_GT(o.volume, 3.5);
  EXPECT_GT(o.gauss_bonnet, 1.8);
  // The torus grid has no superconvergent structure: second derivatives of the P2 map give the
  // generic O(h) (measured 1.18 and 1.03 on levels 3-4).
  EXPECT_GT(o.H, 0.9);
  EXPECT_GT(o.K, 0.9);
}

}  // namespace
}  // namespace vesicle
