// A vesicle at rest rests (MODEL.md 7, equilibrium): the sphere with a constant phase. Its
// discrete Helfrich force is not exactly zero, so a small flow starts and dies out by
// viscosity; after it, with the incremental redistribution, nothing moves beyond the round-off
// of the solve and the energy is constant to 1e-14, while the paper's balance keeps moving the
// nodes (its P2 defect shrinks by about 1.5 % per step on level 1) and the energy with them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "run_fixtures.hpp"
#include "time/run_loop.hpp"

namespace vesicle {
namespace {

constexpr Real kTau = 0.5;
constexpr int kSteps = 50;        // t = 25: E_K from 2e-4 at step 1 to round-off
constexpr int kJudgedSteps = 15;  // t in (17.5, 25]

SimulationSettings sphere_at_rest(MeshRedistribution redistribution) {
  SimulationSettings s;
  s.initial_phase = InitialPhase::constant;
  s.phi_constant = 1;  // a minimum of W: Cahn-Hilliard has nothing to do
  s.tau = kTau;
  s.linear_solver = "umfpack";
  s.model.redistribution = redistribution;
  return s;
}

struct Rest {
  Real node_motion = 0;    // largest max_redistribution over the judged steps
  Real energy_change = 0;  // largest |E^n - E^m| / E over the judged steps
  Real kinetic = 0;        // largest E_K over them
};

Rest judge(const std::vector<StepDiagnostics>& d) {
  Rest r;
  const std::size_t first = d.size() - kJudgedSteps;
  Real lo = d[first].E_total, hi = lo;
  for (std::size_t n = first; n < d.size(); ++n) {
    r.node_motion = std::max(r.node_motion, d[n].max_redistribution);
    r.kinetic = std::max(r.kinetic, d[n].E_K);
    lo = std::min(lo, d[n].E_total);
    hi = std::max(hi, d[n].E_total);
  }
  r.energy_change = (hi - lo) / d.back().E_total;
  return r;
}

TEST(Rest, TheSphereAtRestKeepsItsNodesAndItsEnergy) {
  const Rest incremental = judge(testing::run_steps(
      make_icosphere(1), sphere_at_rest(MeshRedistribution::incremental), kSteps));
  // The balance's nodes are still moving at t = 12.5.
  const Rest balance = judge(testing::run_steps(
      make_icosphere(1), sphere_at_rest(MeshRedistribution::balance), kSteps / 2));
  std::printf("level 1, last %d steps of %.1f: incremental max node motion %.2e, energy change "
              "%.2e, E_K %.2e; balance %.2e, %.2e, %.2e\n",
              kJudgedSteps, kTau, incremental.node_motion, incremental.energy_change,
              incremental.kinetic, balance.node_motion, balance.energy_change, balance.kinetic);
  // What is left is the round-off of the flow solve, whose right-hand side is O(1) (the mesh
  // equation's -(grad_C X, grad_C Z)) while u is 0: E_K stays at 1.7e-19 from t = 15 to 25
  // (measured), |u| about 1e-10, and the nodes move by tau |u|.
  EXPECT_LT(incremental.kinetic, 1e-18);
  EXPECT_LT(incremental.node_motion, 1e-10);
  EXPECT_LT(incremental.energy_change, 1e-12);
  // What the incremental redistribution removes (measured 6.6e-6 and 2.6e-8).
  EXPECT_GT(balance.node_motion, 1e-6);
  EXPECT_GT(balance.energy_change, 1e-9);
}

// The time at which a run with the default tolerances of the equilibrium rule and this window
// stops at equilibrium (t_end if it does not), and the step at which the tolerances began to hold.
struct EquilibriumStop {
  RunResult result;
  Real t = 0;
  std::optional<Real> since;
};
EquilibriumStop stop_at_equilibrium(Real window) {
  Simulation simulation(make_icosphere(1), sphere_at_rest(MeshRedistribution::incremental));
  simulation.initialize();
  TimeStepSettings t;
  t.tau = kTau;
  TimeStepController controller(t);
  StopCriteria stop;
  stop.t_end = kTau * kSteps;
  stop.kinetic_tolerance = 1e-8;
  stop.energy_rate_tolerance = 1e-7;
  stop.equilibrium_window = window;
  RunLoop loop(simulation, nullptr, stop, controller);
  const RunResult r = loop.run();
  return {r, simulation.time(), loop.equilibrium_since()};
}

// The run stops there, before t_end; with a window, exactly the window after the first step of
// the tolerances (they hold from there on: the energy is constant to 1e-14).
TEST(Rest, TheSphereAtRestStopsAtEquilibriumAfterTheWindow) {
  const EquilibriumStop at_once = stop_at_equilibrium(0);
  EXPECT_EQ(at_once.result.reason, StopReason::equilibrium) << to_string(at_once.result.reason);
  EXPECT_LT(at_once.t, kTau * kSteps);
  ASSERT_TRUE(at_once.since.has_value());
  EXPECT_EQ(*at_once.since, at_once.t - kTau);
  const EquilibriumStop windowed = stop_at_equilibrium(3.0);
  EXPECT_EQ(windowed.result.reason, StopReason::equilibrium)
      << to_string(windowed.result.reason);
  EXPECT_EQ(windowed.since, at_once.since);
  EXPECT_NEAR(windowed.t, *at_once.since + 3.0, 1e-9);
}

}  // namespace
}  // namespace vesicle
