#include "time/run_loop.hpp"

#include <fmt/core.h>

#include <algorithm>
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

namespace {

void notify(const RunHooks& hooks, const std::string& text) {
  if (hooks.on_notice) hooks.on_notice(text);
}

// One accepted step (retrying failures, repeating rejections); false if it failed for good,
// with the reason in `result`.
bool advance(Simulation& simulation, TimeStepController& controller, Real t_end,
             const RunHooks& hooks, RunResult& result) {
  const SimulationState before = simulation.state();
  Real tau = std::min(controller.tau(), t_end - simulation.time());
  int failures = 0;
  while (true) {
    try {
      simulation.step(tau);
    } catch (const Error& e) {
      const Real retry = controller.retry_tau(tau);
      if (failures < controller.settings().max_retries && retry > 0) {
        ++failures;
        ++result.retries;
        notify(hooks, fmt::format("{}; retrying with tau = {:.4g}", e.what(), retry));
        tau = retry;
        continue;
      }
      result.reason = StopReason::failure;
      result.message = e.what();
      result.failed_step = before.step + 1;
      result.failed_t = before.t + tau;
      return false;
    }
    const TimeStepController::Verdict verdict = controller.judge(before.fields, simulation.fields(), tau);
    if (verdict.accepted) return true;
    ++result.rejected;
    notify(hooks, fmt::format("step {} rejected: error estimate {:.3g} > tolerance with tau = "
                              "{:.4g}; retrying with tau = {:.4g}",
                              before.step + 1, verdict.error, tau, controller.tau()));
    simulation.restore(before);
    tau = std::min(controller.tau(), t_end - simulation.time());
  }
}

}  // namespace

RunResult run_simulation(Simulation& simulation, SimulationOutput& output,
                         const StopCriteria& criteria, TimeStepController& controller,
                         const RunHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();
  RunResult result;
  // Steps end at t_end up to round-off of the accumulated time.
  const Real t_stop = criteria.t_end - 1e-9 * controller.settings().tau;
  CheckpointWriter* checkpoints = hooks.checkpoints;
  Index checkpointed_step = -1;  // the stop needs no second checkpoint of the same step
  while (true) {
    if (hooks.interrupt && hooks.interrupt->load()) {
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
    if (!advance(simulation, controller, criteria.t_end, hooks, result)) break;
    const StepDiagnostics& d = simulation.diagnostics();
    output.record(simulation);
    if (hooks.on_step) hooks.on_step(simulation);
    if (d.K_min < criteria.K0) {
      result.reason = StopReason::critical_time;
      result.T = d.t;
      break;
    }
    if (d.E_K < criteria.kinetic_tolerance &&
        d.physical_energy_rate() < criteria.energy_rate_tolerance) {
      result.reason = StopReason::equilibrium;
      break;
    }
    if (checkpoints && checkpoints->interval() > 0 &&
        simulation.step_count() % checkpoints->interval() == 0) {
      checkpoints->write(simulation, controller);
      checkpointed_step = simulation.step_count();
      simulation.refresh_solvers();
    }
  }
  if (simulation.step_count() > 0) output.record_fields_if_missing(simulation);
  if (checkpoints && simulation.step_count() != checkpointed_step) {
    checkpoints->write(simulation, controller);
  }
  result.wall_seconds =
      std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace vesicle
