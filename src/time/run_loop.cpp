#include "time/run_loop.hpp"

#include <chrono>
#include <cmath>

#include "common/error.hpp"

namespace vesicle {

std::string to_string(StopReason reason) {
  switch (reason) {
    case StopReason::critical_time: return "critical_time";
    case StopReason::equilibrium: return "equilibrium";
    case StopReason::end_time: return "end_time";
    case StopReason::max_steps: return "max_steps";
    case StopReason::failure: return "failure";
    case StopReason::interrupted: return "interrupted";
  }
  return "unknown";
}

RunResult run_simulation(Simulation& simulation, SimulationOutput& output,
                         const StopCriteria& criteria, const std::atomic<bool>* interrupt,
                         const std::function<void(const Simulation&)>& on_step) {
  const auto start = std::chrono::steady_clock::now();
  RunResult result;
  const Real tau = simulation.settings().tau;
  // Steps end at t_end up to round-off of the accumulated time.
  const Real t_stop = criteria.t_end - 1e-9 * tau;
  while (true) {
    if (interrupt && interrupt->load()) {
      result.reason = StopReason::interrupted;
      break;
    }
    if (simulation.time() >= t_stop) {
      result.reason = StopReason::end_time;
      break;
    }
    if (criteria.max_steps > 0 && simulation.step_count() >= criteria.max_steps) {
      result.reason = StopReason::max_steps;
      break;
    }
    const Real E_previous = simulation.diagnostics().E_total;
    try {
      simulation.step();
    } catch (const Error& e) {
      result.reason = StopReason::failure;
      result.message = e.what();
      break;
    }
    const StepDiagnostics& d = simulation.diagnostics();
    output.record(simulation);
    if (on_step) on_step(simulation);
    if (d.K_min < criteria.K0) {
      result.reason = StopReason::critical_time;
      result.T = d.t;
      break;
    }
    if (d.E_K < criteria.kinetic_tolerance &&
        std::abs(d.E_total - E_previous) / tau < criteria.energy_rate_tolerance) {
      result.reason = StopReason::equilibrium;
      break;
    }
  }
  if (simulation.step_count() > 0) output.record_fields_if_missing(simulation);
  result.wall_seconds =
      std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace vesicle
