#pragma once
// The time loop with the stopping rules of MODEL.md 4.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "time/simulation_output.hpp"

namespace vesicle {

struct StopCriteria {
  Real t_end = 0.5;               ///< stop at this time ("end_time")
  Index max_steps = 0;            ///< stop after this many steps, 0 = no limit ("max_steps")
  Real K0 = -10;                  ///< critical time: first t with min K < K0 ("critical_time")
  Real kinetic_tolerance = 1e-10; ///< equilibrium: E_K below this ...
  Real energy_rate_tolerance = 1e-8;  ///< ... and |E^n - E^{n-1}| / tau below this
};

enum class StopReason { critical_time, equilibrium, end_time, max_steps, failure, interrupted };
std::string to_string(StopReason reason);

struct RunResult {
  StopReason reason = StopReason::end_time;
  std::optional<Real> T;  ///< the critical time, if reached
  std::string message;    ///< what failed, for "failure"
  Real wall_seconds = 0;
};

/// Runs from the simulation's current state until a stopping rule fires, recording every step
/// in `output`. A failed step (vesicle::Error) ends the run with reason "failure" and the
/// message; the output keeps every completed step. `interrupt`, if given, is polled between
/// steps (set by a SIGINT/SIGTERM handler). `on_step` is called after every recorded step.
RunResult run_simulation(Simulation& simulation, SimulationOutput& output,
                         const StopCriteria& criteria, const std::atomic<bool>* interrupt = nullptr,
                         const std::function<void(const Simulation&)>& on_step = {});

}  // namespace vesicle
