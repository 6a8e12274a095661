// The overdamped limit (paper Section 2.3 and appendix, docs/model.md "The overdamped limit"):
// u = -grad_S p - p H nu + b_T + b_N with div_P u = 0 and the Cahn-Hilliard equations, solved
// as the flow step without inertia and viscosity, with friction 1 and Cahn-Hilliard in the
// same system. Its energy law is
// d/dt (E_GL + E_H) = -||u||^2 - m ||grad mu||^2: the discrete energy decreases, the residual
// r^n is small, the area is kept by the local inextensibility, and the sphere with a constant
// phase rests with the pressure p = s~ W(phi)/eps balancing the GL normal force. The variant
// with a global area constraint keeps the same energy law and the total area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "models/energies.hpp"
#include "models/material_functions.hpp"
#include "run_fixtures.hpp"
#include "time/run_loop.hpp"
#include "time/time_step_controller.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;
using testing::relative_energy_residual;
using testing::run_steps;
using testing::shifted_ellipsoid;

SimulationSettings overdamped(SimulationSettings s,
                              AreaConstraint area_constraint = AreaConstraint::local) {
  s.model.model = ReducedModel::overdamped;
  s.model.area_constraint = area_constraint;
  s.linear_solver = "mumps";  // half the time of UMFPACK on this larger system
  return s;
}

struct OverdampedRun {
  std::vector<StepDiagnostics> d;
  Real relative_residual = 0;  // mean |r^n| / mean D^n over t in (kJudgeFrom, kEndTime]
  Real energy_rise = 0;        // sum of the increases of E_total
  Real area_change = 0;        // max |A^n / A^0 - 1|
  Real volume_change = 0;      // max |V^n / V^0 - 1|
  Real div_ratio = 0;          // max ||div_P u^n|| / ||u^n||
  Real pressure_range = 0;     // max p - min p at the end
  Real p_end = 0;              // p^n at the end (its mean)
  Real uH = 0, abs_uH = 0;     // int u.nu H and int |u.nu H| at the end, on S^n
  Real H2 = 0;                 // int H^2 at the end
};

// The energy-law case of the full model (run_fixtures.hpp: shifted ellipsoid, phi0 at its
// equilibrium steepness, eps 0.2, m 0.01, k 0.1) without hydrodynamics, to t = 0.2.
OverdampedRun run_overdamped(int level, Real tau, AreaConstraint area_constraint) {
  OverdampedRun r;
  Simulation simulation(shifted_ellipsoid(level),
                        overdamped(coarse_settings(tau), area_constraint));
  r.d.push_back(simulation.initialize());
  const StepDiagnostics d0 = r.d[0];
  const int steps = static_cast<int>(std::lround(testing::kEndTime / tau));
  for (int n = 1; n <= steps; ++n) {
    const StepDiagnostics& d = r.d.emplace_back(simulation.step());
    r.energy_rise += std::max(0.0, d.E_total - r.d[n - 1].E_total);
    r.area_change = std::max(r.area_change, std::abs(d.area / d0.area - 1));
    r.volume_change = std::max(r.volume_change, std::abs(d.volume / d0.volume - 1));
    const Real u_l2 =
        std::sqrt(2 * kinetic_energy(simulation.surface().geometry(), simulation.fields().u));
    r.div_ratio = std::max(r.div_ratio, d.div_u_l2 / u_l2);
  }
  r.relative_residual = relative_energy_residual(r.d, testing::kJudgeFrom);
  const VecX& p = simulation.fields().p;
  r.pressure_range = p.maxCoeff() - p.minCoeff();
  r.p_end = p.mean();
  const SurfaceGeometry& geometry = simulation.surface().geometry();
  const SurfaceFields& f = simulation.fields();
  const Index n2 = geometry.mesh().n_p2_nodes();
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const auto& N = geometry.tables().p2_values[q];
      Real H = 0;
      Vec3 u = Vec3::Zero();
      for (int a = 0; a < 6; ++a) {
        H += N[a] * f.H[dofs[a]];
        u += N[a] * node_vector(f.u, n2, dofs[a]);
      }
      r.uH += g.JxW * u.dot(g.nu) * H;
      r.abs_uH += g.JxW * std::abs(u.dot(g.nu) * H);
      r.H2 += g.JxW * H * H;
    }
  }
  std::printf("overdamped (%s area), level %d, tau %.4f: E %.6f -> %.6f, mean|r|/mean D = %.4f, energy "
              "rise %.2e, max |A/A0 - 1| %.2e, max |V/V0 - 1| %.2e, max ||div u|| / ||u|| "
              "%.2e, E_K %.1e, p in [%.4f, %.4f]\n",
              area_constraint == AreaConstraint::local ? "local" : "global", level, tau, d0.E_total, r.d.back().E_total, r.relative_residual, r.energy_rise,
              r.area_change, r.volume_change, r.div_ratio, r.d.back().E_K, p.minCoeff(),
              p.maxCoeff());
  return r;
}

// One run (level 2, tau = 0.01, 9 s) judged for the energy law and the area.
TEST(Overdamped, EnergyDecreasesTheBalanceHoldsAndTheAreaIsKept) {
  const OverdampedRun r = run_overdamped(2, 0.01, AreaConstraint::local);
  // No kinetic energy in the limit.
  EXPECT_EQ(r.d.back().E_K, 0.0);
  // The energy never rises (the tolerance is round-off of the energy sums) ...
  EXPECT_LE(r.energy_rise, 1e-12 * r.d[0].E_total);
  // ... and falls by a visible amount (measured 8.133 -> 7.758).
  EXPECT_LT(r.d.back().E_total, r.d[0].E_total - 0.1);
  // The residual r^n = (E^n - E^{n-1})/tau + ||u^n||^2 + m ||grad mu^n||^2 is the O(tau + h)
  // error of the scheme: measured 0.0439 here (the full model's is 0.1425,
  // energy_law_test.cpp).
  EXPECT_LT(r.relative_residual, 0.1);
  // The surface moves: the enclosed volume changes (it is not constrained; measured 1.8e-2) ...
  EXPECT_GT(r.volume_change, 1e-3);
  // ... while the area is kept to the discretization error, div_P u = 0 against P1 (measured
  // 4.2e-4).
  EXPECT_LT(r.area_change, 0.1 * r.volume_change);
}

// The variant with only a global area constraint (paper appendix): one constant multiplier p
// with int div_P u^n = 0, so u_T = mu grad phi and u_N = -p H + b_N; the energy law is the same,
// since the constant pressure does no work on a u with int div_P u = 0.
TEST(Overdamped, GlobalAreaConstraintKeepsTheAreaAndTheEnergyLaw) {
  const OverdampedRun r = run_overdamped(2, 0.01, AreaConstraint::global);
  EXPECT_LE(r.energy_rise, 1e-12 * r.d[0].E_total);
  EXPECT_LT(r.d.back().E_total, r.d[0].E_total - 0.1);
  // Measured 0.0603 (0.0439 with local inextensibility).
  EXPECT_LT(r.relative_residual, 0.1);
  // Measured 6.5e-4, the volume changing by 2.8e-2.
  EXPECT_GT(r.volume_change, 1e-3);
  EXPECT_LT(r.area_change, 0.1 * r.volume_change);
  // The pressure is one number.
  EXPECT_EQ(r.pressure_range, 0.0);
  // It is the continuous multiplier int b_N H / int H^2 (MODEL.md 7), not the appendix's
  // int b_N H / int H: with b_N = u_N + p H, int b_N H / int H^2 = p + int u_N H / int H^2, and
  // the constraint int div_P u = -int u_N H = 0 makes the second term vanish up to the
  // discretization (measured -1.2e-2 of int |u_N H|, on S^n with the lifted u^n, and the two
  // values of p 0.9 % apart); int H in the denominator would be p int H^2 / int H, about -2 p
  // here.
  const Real p_formula = r.p_end + r.uH / r.H2;
  std::printf("global area: p %.5f, int b_N H / int H^2 %.5f, int u_N H / int |u_N H| %.2e\n",
              r.p_end, p_formula, r.uH / r.abs_uH);
  EXPECT_LT(std::abs(r.uH), 3e-2 * r.abs_uH);
  EXPECT_NEAR(p_formula, r.p_end, 3e-2 * std::abs(r.p_end));
}

// The adaptive step's error estimate (TimeStepController with velocity_is_state false, as
// simulation_setup sets it for the overdamped limit): phi and the material displacement tau u.
TimeStepSettings adaptive_overdamped(Real tau, Real tolerance) {
  TimeStepSettings t;
  t.adaptive = true;
  t.velocity_is_state = false;
  t.tau = tau;
  t.tolerance = tolerance;
  return t;
}

// Steps of h to t = 0.05, then one of 2h (r = 2): the estimate of that step.
Real estimate_after_doubling(Real h) {
  Simulation simulation(shifted_ellipsoid(2), overdamped(coarse_settings(h)));
  simulation.initialize();
  TimeStepController controller(adaptive_overdamped(h, 1e30));  // judges, never rejects
  const int steps = static_cast<int>(std::lround(0.05 / h));
  Real e = 0;
  for (int n = 0; n <= steps; ++n) {
    const Real tau = n < steps ? h : 2 * h;
    const SurfaceFields before = simulation.fields();
    simulation.step(tau);
    e = controller.judge(before, simulation.fields(), tau).error;
  }
  return e;
}

// A local error estimate of backward Euler falls like tau^2. Measured 1.768e-3 and 5.322e-4
// (order 1.73); the full model's estimate from the increments of u instead, 6.245e-2 and
// 1.781e-2 here, falls as well on this case, but not once the steps are small (next test).
TEST(Overdamped, TheStepErrorEstimateFallsLikeTauSquared) {
  const Real coarse = estimate_after_doubling(0.01), fine = estimate_after_doubling(0.005);
  const Real order = std::log2(coarse / fine);
  std::printf("overdamped step error estimate after doubling h = 0.01, 0.005: %.3e, %.3e "
              "(order %.2f)\n", coarse, fine, order);
  EXPECT_GT(order, 1.5);  // a first-order or constant estimate gives 1 or 0
}

// The same case with the adaptive step at tolerance 1e-3 to t = 0.2. Measured: 14 steps, 1
// rejected, tau 0.0051 to 0.028. With the increments of u in the estimate (velocity_is_state
// true) the run stays at tau_min = 1e-7 (max_steps at t = 0.01, 90 of 100 steps rejected): the
// nodal u changes in every step by an amount that does not scale with tau (the estimate of a
// doubled step after steps of 0.01 is 1.2e-2 at h = 1e-3 and 1.2e-1 at h = 1e-5); the BGN
// redistribution moves the nodes by 7.7e-5 per step at tau = 1e-5 (tau |u| = 1.2e-5), and |u|
// goes from 0.857 to 1.162 in the first step after tau falls from 0.01 to 1e-5.
TEST(Overdamped, AnAdaptiveRunReachesItsEndWithoutCollapsing) {
  Simulation simulation(shifted_ellipsoid(2), overdamped(coarse_settings(0.01)));
  simulation.initialize();
  TimeStepController controller(adaptive_overdamped(0.01, 1e-3));
  StopCriteria stop;
  stop.t_end = testing::kEndTime;
  stop.max_steps = 100;
  Real tau_min = 1, tau_max = 0;
  RunHooks hooks;
  hooks.on_step = [&](const Simulation& s) {
    tau_min = std::min(tau_min, s.diagnostics().tau);
    tau_max = std::max(tau_max, s.diagnostics().tau);
  };
  RunLoop loop(simulation, nullptr, stop, controller, hooks);
  const RunResult r = loop.run();
  std::printf("adaptive overdamped run to t = %.2f: %s at t = %.4f after %lld steps (%d rejected), "
              "tau in [%.3g, %.3g]\n",
              stop.t_end, to_string(r.reason).c_str(), simulation.time(),
              static_cast<long long>(simulation.step_count()), r.rejected, tau_min, tau_max);
  EXPECT_EQ(r.reason, StopReason::end_time) << to_string(r.reason);
  EXPECT_GT(tau_min, 1e-4);
}

// The sphere with phi = 1/2 (W(1/2) = 9/64, not a minimum of W): the GL normal force
// s~ W/eps H nu is balanced by the constant pressure p = s~ W/eps (MODEL.md 7) and the Helfrich
// force vanishes up to its discretization error, so nothing moves; Cahn-Hilliard keeps phi
// constant. Step 1 is left out: its H^1 differs from the pre-relaxation's H^0 (E_H falls by
// 4e-4 in it and 4e-6 in step 2, on this level; the energy is judged from step 2 on), after which the velocity is the steady discretization error of
// the forces: ||u|| 9.6e-4, 1.0e-3, 9.8e-5 on levels 1, 2, 3 (3e-5 times that with phi = 1,
// where there is no GL force).
TEST(Overdamped, TheSphereWithAConstantPhaseRests) {
  SimulationSettings s = overdamped(coarse_settings(0.01));
  s.initial_phase = InitialPhase::constant;
  s.phi_constant = 0.5;
  Simulation simulation(make_icosphere(2), s);
  const std::vector<StepDiagnostics> d = run_steps(simulation, 5);
  const ModelParameters& par = s.model;
  const Real p_exact = par.s_tilde() * double_well(0.5) / par.eps;
  const Real gl_force = 2 * p_exact * std::sqrt(4 * M_PI);  // ||s~ W/eps H|| on the unit sphere
  const VecX& p = simulation.fields().p;
  const Real p_error = (p.array() - p_exact).abs().maxCoeff();
  const Real phi_error = (simulation.fields().phi.array() - 0.5).abs().maxCoeff();
  Real max_u = 0, max_energy_change = 0;
  for (std::size_t n = 2; n < d.size(); ++n) {
    // D^n = ||u^n||^2: mu is constant.
    max_u = std::max(max_u, std::sqrt(d[n].dissipation));
    max_energy_change = std::max(max_energy_change, std::abs(d[n].E_total - d[2].E_total));
  }
  std::printf("overdamped sphere at rest, level 2, steps 2-5: max ||u|| %.2e (GL force %.3f), "
              "max |p - s~ W/eps| %.2e of %.4f, max |phi - 1/2| %.1e, max |E^n - E^2| %.2e of "
              "%.4f\n",
              max_u, gl_force, p_error, p_exact, phi_error, max_energy_change, d[2].E_total);
  EXPECT_LT(phi_error, 1e-12);
  // Measured 1.6e-5 relative.
  EXPECT_LT(p_error, 1e-4 * p_exact);
  // Measured 2.1e-4 of the force the pressure balances.
  EXPECT_LT(max_u, 1e-3 * gl_force);
  // Measured 3.7e-9 relative (steps of tau D^n).
  EXPECT_LT(max_energy_change, 2e-8 * d[2].E_total);
}

}  // namespace
}  // namespace vesicle
