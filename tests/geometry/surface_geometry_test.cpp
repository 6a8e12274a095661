// Geometry of the curved P2 surface against exact values (MODEL.md 1, 7): sign conventions,
// area, volume, Gauss-Bonnet, H and B on the sphere, cache invalidation.
#include "geometry/surface_geometry.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "common/observed_order.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

constexpr Real pi = std::numbers::pi;

Real max_edge(const SurfaceMeshData& d) {
  Real h = 0;
  for (const auto& e : d.mesh.edges()) h = std::max(h, (d.nodes.row(e[0]) - d.nodes.row(e[1])).norm());
  return h;
}

TEST(SurfaceGeometry, UnitSphereSignConventions) {
  const SurfaceMeshData d = make_icosphere(3);
  const SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(8));
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const auto& g = geometry.at(t, q);
      ASSERT_NEAR(g.nu.dot(g.x.normalized()), 1.0, 1e-3) << "normal not outward, element " << t;
      ASSERT_NEAR(g.H, -2.0, 0.05);
      ASSERT_NEAR(g.K, 1.0, 0.05);
      // B = -P on the unit sphere, and B nu = 0 exactly.
      ASSERT_LT((g.B + g.P()).norm(), 0.05);
      ASSERT_LT((g.B * g.nu).norm(), 1e-12);
      // Surface gradients are tangential, and the P2 basis sums to one (gradients sum to 0).
      ASSERT_LT((g.nu.transpose() * g.grad_p2).norm(), 1e-12);
      ASSERT_LT(g.grad_p2.rowwise().sum().norm(), 1e-11);
      ASSERT_LT(g.grad_p1.rowwise().sum().norm(), 1e-11);
    }
  }
}

TEST(SurfaceGeometry, SurfaceGradientOfCoordinatesIsTheProjection) {
  // grad_C X = P on any surface: sum_a X_a (x) grad_S phi_a equals J g^-1 J^T = P exactly.
  const SurfaceMeshData d = make_icosphere(2);
  const SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(6));
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = d.mesh.p2_nodes(t);
    Eigen::Matrix<double, 3, 6> X;
    for (int a = 0; a < 6; ++a) X.col(a) = d.nodes.row(dofs[a]).transpose();
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const auto& g = geometry.at(t, q);
      ASSERT_LT((X * g.grad_p2.transpose() - g.P()).norm(), 1e-12);
    }
  }
}

struct SphereErrors {
  Real h, area, volume, gauss_bonnet, H_l2, B_l2;
};

SphereErrors sphere_errors(int level) {
  const SurfaceMeshData d = make_icosphere(level);
  const SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(10));
  Real int_K = 0, H2 = 0, B2 = 0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const auto& g = geometry.at(t, q);
      int_K += g.K * g.JxW;
      H2 += std::pow(g.H + 2.0, 2) * g.JxW;
      B2 += (g.B + g.P()).squaredNorm() * g.JxW;
    }
  }
  return {max_edge(d), std::abs(geometry.area() - 4 * pi),
          std::abs(geometry.volume() - 4 * pi / 3), std::abs(int_K - 4 * pi), std::sqrt(H2),
          std::sqrt(B2)};
}

TEST(SurfaceGeometry, SphereConvergenceOrders) {
  std::vector<Real> h, area, volume, gb, H, B;
  for (int level = 1; level <= 4; ++level) {
    const SphereErrors e = sphere_errors(level);
    h.push_back(e.h);
    area.push_back(e.area);
    volume.push_back(e.volume);
    gb.push_back(e.gauss_bonnet);
    H.push_back(e.H_l2);
    B.push_back(e.B_l2);
    std::printf("level %d h %.4e area %.3e volume %.3e GB %.3e H %.3e B %.3e\n", level, e.h,
                e.area, e.volume, e.gauss_bonnet, e.H_l2, e.B_l2);
  }
  const auto o_area = observed_orders(h, area).back();
  const auto o_volume = observed_orders(h, volume).back();
  const auto o_gb = observed_orders(h, gb).back();
  const auto o_H = observed_orders(h, H).back();
  const auto o_B = observed_orders(h, B).back();
  std::printf("orders: area %.2f volume %.2f GB %.2f H %.2f B %.2f\n", o_area, o_volume, o_gb,
              o_H, o_B);
  // Isoparametric P2: geometric error of area and volume O(h^{2k}) = O(h^4).
  EXPECT_GT(o_area, 3.7);
  EXPECT_GT(o_volume, 3.7);
  // Curvatures from second derivatives of the P2 map: O(h) on a general P2 surface, O(h^2) on
  // the icosphere, whose edge nodes sit at the arc midpoints (MODEL.md 3.3; measured 2.00).
  EXPECT_GT(o_H, 1.8);
  EXPECT_GT(o_B, 1.8);
  EXPECT_GT(o_gb, 1.8);
}

TEST(SurfaceGeometry, MovingNodesRecomputesTheCache) {
  const SurfaceMeshData d = make_icosphere(2);
  SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(8));
  const Real area = geometry.area();
  const Real H = geometry.at(5, 0).H;
  geometry.move_nodes(d.nodes);  // X -> 2 X
  EXPECT_NEAR(geometry.area(), 4 * area, 1e-12 * area);
  EXPECT_NEAR(geometry.at(5, 0).H, H / 2, 1e-12);
}

TEST(SurfaceGeometry, InvertedElementIsReported) {
  SurfaceMeshData d = make_icosphere(1);
  // Collapse element 3 onto a point: all its nodes at the same position.
  const auto dofs = d.mesh.p2_nodes(3);
  for (Index n : dofs) d.nodes.row(n) = d.nodes.row(dofs[0]);
  for (GeometryCache cache : {GeometryCache::full, GeometryCache::none}) {
    try {
      SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(4), cache);
      FAIL() << "expected an error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos) << e.what();
    }
  }
}

TEST(SurfaceGeometry, SurfacePointIsTheFirstOrderOfTheCache) {
  const SurfaceMeshData d = make_icosphere(2);
  const SurfaceGeometry full(d.mesh, d.nodes, triangle_quadrature(8));
  const SurfaceGeometry light(d.mesh, d.nodes, triangle_quadrature(8), GeometryCache::none);
  for (Index t = 0; t < full.n_elements(); ++t) {
    const ElementNodes X = light.element_nodes(t);
    for (Index q = 0; q < full.n_quadrature_points(); ++q) {
      const SurfacePoint p = light.surface_point(X, q);
      const QuadraturePointGeometry& g = full.at(t, q);
      ASSERT_EQ(p.x, g.x);
      ASSERT_EQ(p.J, g.J);
      ASSERT_EQ(p.g_inv, g.g_inv);
      ASSERT_EQ(p.JxW, g.JxW);
      ASSERT_EQ(p.nu, g.nu);
    }
  }
  EXPECT_EQ(light.area(), full.area());
  EXPECT_EQ(light.volume(), full.volume());
}

TEST(SurfaceGeometry, SameCacheWithOneAndTwoThreads) {
  const SurfaceMeshData d = make_icosphere(3);
  omp_set_num_threads(1);
  const SurfaceGeometry one(d.mesh, d.nodes, triangle_quadrature(8));
  omp_set_num_threads(2);
  const SurfaceGeometry two(d.mesh, d.nodes, triangle_quadrature(8));
  for (Index t = 0; t < one.n_elements(); ++t) {
    for (Index q = 0; q < one.n_quadrature_points(); ++q) {
      ASSERT_EQ(one.at(t, q).B, two.at(t, q).B);
      ASSERT_EQ(one.at(t, q).JxW, two.at(t, q).JxW);
    }
  }
  EXPECT_EQ(one.area(), two.area());
}

}  // namespace
}  // namespace vesicle
