#pragma once
// The time loop with the stopping rules of MODEL.md 4, step size control, retries of failed
// steps and checkpoints.
#include <atomic>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "time/checkpoint.hpp"
#include "time/simulation_output.hpp"
#include "time/time_step_controller.hpp"

namespace vesicle {

struct StopCriteria {
  Real t_end = 0.5;               ///< stop at this time ("end_time")
  Index max_steps = 0;            ///< stop after this many steps, 0 = no limit ("max_steps")
  Real K0 = -10;                  ///< critical time: first t with min K < K0 ("critical_time")
  Real kinetic_tolerance = 1e-10; ///< equilibrium: E_K below this ...
  Real energy_rate_tolerance = 1e-8;  ///< ... and |E^n - E^{n-1}| / tau below this ...
  /// ... in every step of the last window of this length (0: the last step alone): a single step
  /// whose rate happens to be small does not stop a run whose energy still drifts
  Real equilibrium_window = 1.0;
  /// The equilibrium tolerances at one step: E_K and |dE_total/dt| below theirs.
  bool at_rest(Real E_K, Real energy_rate) const {
    return E_K < kinetic_tolerance && std::abs(energy_rate) < energy_rate_tolerance;
  }
};

enum class StopReason { critical_time, equilibrium, end_time, max_steps, failure, interrupted };
std::string to_string(StopReason reason);

struct RunResult {
  StopReason reason = StopReason::end_time;
  std::optional<Real> T;  ///< the critical time, if reached
  std::string message;    ///< what failed, for "failure"
  Index failed_step = 0;  ///< the step that failed (for "failure")
  Real failed_t = 0;      ///< the time that step would have reached
  int retries = 0;        ///< failed steps retried with a smaller tau
  int rejected = 0;       ///< steps rejected by the step size controller
  Real wall_seconds = 0;
};

/// Optional parts of a run.
struct RunHooks {
  /// Polled between steps (set by a SIGINT/SIGTERM handler): the run stops after the current
  /// step with reason "interrupted".
  const std::atomic<bool>* interrupt = nullptr;
  /// Called after every recorded step.
  std::function<void(const Simulation&)> on_step;
  /// Called for every retried or rejected step, with a one-line description.
  std::function<void(const std::string&)> on_notice;
  /// Writes checkpoints every interval steps and at the stop (also after a failure: of the last
  /// good step). After each checkpoint the solvers are refreshed (see Simulation).
  CheckpointWriter* checkpoints = nullptr;
};

/// The run loop, whole (run()) or one step at a time for a driver that acts between steps
/// (the Python module).
///
/// Each accepted step is recorded in the output (if any) and, every checkpoint interval, in a
/// checkpoint after which the solvers are refreshed. The steps have the controller's tau, the
/// last one shortened to end at t_end. A step that throws vesicle::Error is retried with the
/// controller's retry tau up to max_retries times; then it fails for good ("failure", with the
/// message in result()).
class RunLoop {
 public:
  /// `output` may be null (nothing is written); the simulation, output and controller must
  /// outlive the loop.
  RunLoop(Simulation& simulation, SimulationOutput* output, StopCriteria criteria,
          TimeStepController& controller, RunHooks hooks = {});

  /// The rule that stops the run before another step: interrupted, end_time or max_steps.
  std::optional<StopReason> stop_before_step() const;
  /// One accepted step, after the mesh adaptation if one is due; the rule that stops the run
  /// after it (failure, critical_time, equilibrium), if any. After a failure the state is that
  /// of the last good step.
  std::optional<StopReason> step();
  /// Ends the run with `reason`: the final snapshot if missing and a checkpoint of the current
  /// step if none was written at it. Returns result() with the reason and the wall time.
  const RunResult& finish(StopReason reason);
  /// Steps until a stopping rule holds (stop_before_step, then step), then finish().
  const RunResult& run();

  /// What the loop counted so far (retries, rejections, the failure message, T).
  const RunResult& result() const { return result_; }
  /// The stopping rules; a driver may change them between steps (a new end time).
  StopCriteria& criteria() { return criteria_; }
  const StopCriteria& criteria() const { return criteria_; }
  /// The hooks; a driver may change them between steps.
  RunHooks& hooks() { return hooks_; }
  /// The time at which the steps that satisfy the equilibrium rule's tolerances without a break
  /// began (t^{n-1} of the first), if the last step satisfied them: what a checkpoint keeps so
  /// that a restarted run stops where the uninterrupted one does.
  std::optional<Real> equilibrium_since() const { return equilibrium_since_; }
  void restore_equilibrium_since(std::optional<Real> t) { equilibrium_since_ = t; }

 private:
  Simulation& simulation_;
  SimulationOutput* output_;
  StopCriteria criteria_;
  TimeStepController& controller_;
  RunHooks hooks_;
  RunResult result_;
  Clock::time_point start_;
  Index checkpointed_step_ = -1;  // the stop needs no second checkpoint of the same step
  std::optional<Real> equilibrium_since_;
};

/// Runs from the simulation's current state until a stopping rule fires, recording every
/// accepted step in `output` (see RunLoop). The output and the checkpoints keep every
/// completed step.
RunResult run_simulation(Simulation& simulation, SimulationOutput& output,
                         const StopCriteria& criteria, TimeStepController& controller,
                         const RunHooks& hooks = {});

}  // namespace vesicle
