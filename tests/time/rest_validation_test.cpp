// A vesicle that comes to rest stops at equilibrium (docs/results/equilibrium.md): phi0 with
// k = 0.5 relaxes to a convex shape, no neck. The test sets the keys of
//
//   vesicle run --set level=3 --set eps=0.05 --set alpha=14.142 --set k1=0.5 --set k2=0.5
//       --set adaptive_tau=true --set t_end=0 --set t_max=100 --set redistribution=incremental
//
// stops with `equilibrium` (measured: t = 31.75 after 449 steps here, 58 s of CPU), the
// window rule's tolerances holding for the whole last time unit. With the default balance the
// nodes keep moving at rest and the energy with them (2.3e-5 per unit time at t = 25): that run
// goes to t_max. About a minute: validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/config/config_reader.hpp"
#include "time/run_loop.hpp"
#include "time/simulation.hpp"
#include "time/simulation_keys.hpp"
#include "time/simulation_setup.hpp"

namespace vesicle {
namespace {

TEST(RestValidation, ThePhi0VesicleWithStiffPhasesStopsAtEquilibrium) {
  Config config(simulation_schema());
  for (const char* assignment :
       {"level=3", "eps=0.05", "alpha=14.142", "k1=0.5", "k2=0.5", "adaptive_tau=true", "t_end=0",
        "t_max=100", "redistribution=\"incremental\""}) {
    apply_override(config, assignment);
  }
  SimulationSetup setup = make_simulation_setup(config);
  Simulation simulation(std::move(setup.surface), setup.settings);
  simulation.initialize();
  TimeStepController controller(setup.time_step);
  RunLoop loop(simulation, nullptr, setup.stop, controller);
  const RunResult result = loop.run();
  const StepDiagnostics at_stop = simulation.diagnostics();
  std::printf("stop %s at t = %.4f after %ld steps: E_K %.3e, E_total %.10f, min K %.4f\n",
              to_string(result.reason).c_str(), at_stop.t, static_cast<long>(at_stop.step),
              at_stop.E_K, at_stop.E_total, at_stop.K_min);
  EXPECT_EQ(result.reason, StopReason::equilibrium) << to_string(result.reason);
  EXPECT_LT(at_stop.t, 60);
  // At rest, not frozen early: the flow has died out (E_K from its peak 0.14 to 6e-9) and the
  // shape is convex (min K 0.556 measured; a neck would be below 0).
  EXPECT_LT(at_stop.E_K, setup.stop.kinetic_tolerance);
  EXPECT_GT(at_stop.K_min, 0.5);
  // And it stays at rest: 100 more steps of 0.1 change the energy by 8e-9 relative (measured;
  // the parasitic flow of the discretization, E_K 5.6e-9, keeps it from being exactly constant).
  Real drift = 0;
  for (int n = 0; n < 100; ++n) {
    const StepDiagnostics& d = simulation.step(0.1);
    drift = std::max(drift, std::abs(d.E_total - at_stop.E_total) / at_stop.E_total);
  }
  std::printf("the next 10 time units: |E - E_stop| / E_stop <= %.2e, E_K %.3e\n", drift,
              simulation.diagnostics().E_K);
  EXPECT_LT(drift, 2e-8);
  EXPECT_LT(simulation.diagnostics().E_K, setup.stop.kinetic_tolerance);
}

}  // namespace
}  // namespace vesicle
