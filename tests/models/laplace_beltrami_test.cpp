// -Lap_S f + f = g on the sphere and the ellipsoid (MODEL.md 7): P2 isoparametric surface finite
// elements converge with L2 order 3 and H1 order 2.
#include "models/laplace_beltrami_problem.hpp"

#include <gtest/gtest.h>

#include "common/observed_order.hpp"

namespace vesicle {
namespace {

struct Orders {
  Real l2, h1;
};

Orders finest_orders(LaplaceBeltramiSurface surface, int first, int last) {
  std::vector<Real> h, l2, h1;
  for (const auto& r : laplace_beltrami_study(surface, first, last)) {
    std::printf("%s level %d h %.4e dofs %d L2 %.4e H1 %.4e\n", to_string(surface).c_str(),
                r.level, r.h, r.dofs, r.l2_error, r.h1_error);
    h.push_back(r.h);
    l2.push_back(r.l2_error);
    h1.push_back(r.h1_error);
  }
  return {observed_orders(h, l2).back(), observed_orders(h, h1).back()};
}

// quick: three levels; the orders are already close to their asymptotic values.
TEST(LaplaceBeltrami, SphereOrdersQuick) {
  const Orders o = finest_orders(LaplaceBeltramiSurface::sphere, 1, 3);
  EXPECT_GT(o.l2, 2.7);
  EXPECT_GT(o.h1, 1.8);
}

TEST(LaplaceBeltrami, EllipsoidOrdersQuick) {
  const Orders o = finest_orders(LaplaceBeltramiSurface::ellipsoid, 1, 3);
  EXPECT_GT(o.l2, 2.7);
  EXPECT_GT(o.h1, 1.8);
}

}  // namespace
}  // namespace vesicle
