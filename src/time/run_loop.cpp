#include "time/run_loop.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/stopwatch.hpp"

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

RunLoop::RunLoop(Simulation& simulation, SimulationOutput* output, StopCriteria criteria,
                 TimeStepController& controller, RunHooks hooks)
    : simulation_(simulation),
      output_(output),
      criteria_(criteria),
      controller_(controller),
      hooks_(std::move(hooks)),
      start_(Clock::now()) {}

std::optional<StopReason> RunLoop::stop_before_step() const {
  if (hooks_.interrupt && hooks_.interrupt->load()) return StopReason::interrupted;
  // Steps end at t_end up to round-off of the accumulated time.
  const Real t_stop = criteria_.t_end - 1e-9 * controller_.settings().tau;
  if (simulation_.time() >= t_stop) return StopReason::end_time;
  if (criteria_.max_steps > 0 && simulation_.step_count() >= criteria_.max_steps) {
    return StopReason::max_steps;
  }
  return std::nullopt;
}

std::optional<StopReason> RunLoop::step() {
  const TimeStepControllerState controller_before = controller_.state();
  try {
    if (const auto report = simulation_.adapt_if_due(); report && report->changed()) {
      controller_.mesh_modified();
      notify(hooks_, fmt::format("after step {}: mesh adapted, {} -> {} triangles",
                                 simulation_.step_count(), report->triangles_before,
                                 report->triangles_after));
    }
  } catch (const Error& e) {
    result_.reason = StopReason::failure;
    result_.message = e.what();
    result_.failed_step = simulation_.step_count() + 1;
    result_.failed_t = simulation_.time();
    return StopReason::failure;
  }
  const Real E_previous = simulation_.diagnostics().E_total;
  const Real t_previous = simulation_.time();
  if (!advance(simulation_, controller_, criteria_.t_end, hooks_, result_)) {
    // The last good step is the one before the adaptation: so its checkpoint is.
    if (simulation_.undo_adaptation()) controller_.restore(controller_before);
    return StopReason::failure;
  }
  const StepDiagnostics& d = simulation_.diagnostics();
  if (output_) output_->record(simulation_);
  if (hooks_.on_step) hooks_.on_step(simulation_);
  if (d.K_min < criteria_.K0) {
    result_.T = d.t;
    return StopReason::critical_time;
  }
  if (criteria_.at_rest(d.E_K, (d.E_total - E_previous) / d.tau)) {
    if (!equilibrium_since_) equilibrium_since_ = t_previous;
    // The window is measured up to round-off of the accumulated time.
    const Real window = criteria_.equilibrium_window - 1e-9 * d.tau;
    if (d.t - *equilibrium_since_ >= window) return StopReason::equilibrium;
  } else {
    equilibrium_since_.reset();
  }
  CheckpointWriter* checkpoints = hooks_.checkpoints;
  if (checkpoints && checkpoints->interval() > 0 &&
      simulation_.step_count() % checkpoints->interval() == 0) {
    checkpoints->write(simulation_, controller_, equilibrium_since_);
    checkpointed_step_ = simulation_.step_count();
    simulation_.refresh_solvers();
  }
  return std::nullopt;
}

const RunResult& RunLoop::finish(StopReason reason) {
  result_.reason = reason;
  if (output_ && simulation_.step_count() > 0) output_->record_fields_if_missing(simulation_);
  if (hooks_.checkpoints && simulation_.step_count() != checkpointed_step_) {
    hooks_.checkpoints->write(simulation_, controller_, equilibrium_since_);
    checkpointed_step_ = simulation_.step_count();
  }
  result_.wall_seconds = seconds_since(start_);
  return result_;
}

const RunResult& RunLoop::run() {
  std::optional<StopReason> reason;
  while (!(reason = stop_before_step()) && !(reason = step())) {
  }
  return finish(*reason);
}

RunResult run_simulation(Simulation& simulation, SimulationOutput& output,
                         const StopCriteria& criteria, TimeStepController& controller,
                         const RunHooks& hooks) {
  return RunLoop(simulation, &output, criteria, controller, hooks).run();
}

}  // namespace vesicle
