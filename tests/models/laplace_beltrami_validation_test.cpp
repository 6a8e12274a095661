// The foundation's acceptance study (issue: L2 order >= 2.8, H1 order >= 1.8 on the finest pair
// of at least 4 refinements, sphere and ellipsoid).
#include <gtest/gtest.h>

#include "common/observed_order.hpp"
#include "models/laplace_beltrami_problem.hpp"

namespace vesicle {
namespace {

void check_study(LaplaceBeltramiSurface surface) {
  std::vector<Real> h, l2, h1;
  for (const auto& r : laplace_beltrami_study(surface, 1, 5)) {
    h.push_back(r.h);
    l2.push_back(r.l2_error);
    h1.push_back(r.h1_error);
  }
  EXPECT_GE(observed_orders(h, l2).back(), 2.8);
  EXPECT_GE(observed_orders(h, h1).back(), 1.8);
}

TEST(LaplaceBeltramiValidation, Sphere) { check_study(LaplaceBeltramiSurface::sphere); }
TEST(LaplaceBeltramiValidation, Ellipsoid) { check_study(LaplaceBeltramiSurface::ellipsoid); }

}  // namespace
}  // namespace vesicle
