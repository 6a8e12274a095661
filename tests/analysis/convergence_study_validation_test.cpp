// The reduced convergence study of docs/validation.md ("Convergence study"): levels 3 and 4
// against level 5, one step of tau = 0.004 on level 3 (tau / 8 per level), eps = 0.1, Re = 1,
// k = 0.02, from the smooth phi0 = tanh(x / (sqrt 2 eps)): phi1 is clipped at +1, a kink that
// limits the interpolation of the initial data to e_phi ~ h^2 and e_E ~ h (docs/validation.md).
#include "analysis/convergence_study.hpp"

#include <gtest/gtest.h>

#include <fmt/core.h>

#include <cmath>

#include "common/observed_order.hpp"

namespace vesicle {
namespace {

TEST(ConvergenceStudyValidation, OrdersOfPhiXAndU) {
  ConvergenceStudySettings c;
  SimulationSettings& s = c.simulation;
  s.model.eps = 0.1;
  s.model.m = 1e-3;
  s.model.Re = 1;
  s.model.k = {0.02, 0.02};
  s.initial_phase = InitialPhase::phi0;
  s.alpha = 1 / (std::sqrt(2.0) * s.model.eps);
  // Level 2 is pre-asymptotic for the velocity (e_u order 1.12 on levels 2 -> 3 against 4,
  // docs/validation.md "Convergence study"), so the study starts at level 3.
  c.levels = {3, 4};
  c.reference_level = 5;
  c.t_end = 0.004;
  c.coarse_steps = 1;
  const ConvergenceStudyResult r =
      run_convergence_study(c, [](const std::string& line) { fmt::print("{}\n", line); });
  ASSERT_EQ(r.levels.size(), 2u);
  const LevelErrors &a = r.levels[0], &b = r.levels[1];
  for (const LevelErrors& e : r.levels) {
    fmt::print("level {} h {:.4e} tau {:.4e}: e_X {:.4e} e_u {:.4e} e_phi {:.4e} e_A {:.4e} "
               "e_div {:.4e} e_E {:.4e}\n",
               e.level, e.h, e.tau, e.e_X, e.e_u, e.e_phi, e.e_A, e.e_div, e.e_E);
  }
  auto order = [&](Real ea, Real eb) { return observed_orders({a.h, b.h}, {ea, eb})[0]; };
  fmt::print("orders: X {:.2f} u {:.2f} phi {:.2f} A {:.2f} div {:.2f} E {:.2f}\n",
             order(a.e_X, b.e_X), order(a.e_u, b.e_u), order(a.e_phi, b.e_phi),
             order(a.e_A, b.e_A), order(a.e_div, b.e_div), order(a.e_E, b.e_E));
  EXPECT_GE(order(a.e_phi, b.e_phi), 2.5);
  EXPECT_GE(order(a.e_X, b.e_X), 2.5);
  EXPECT_GE(order(a.e_u, b.e_u), 1.7);
}

}  // namespace
}  // namespace vesicle
