#pragma once
// The step size: fixed, or adapted to an estimate of the local time discretization error, with
// failed steps retried at a smaller tau (docs/model.md "Time step control").
#include "models/surface_fields.hpp"

namespace vesicle {

/// How the adaptive step follows the error estimate (docs/model.md "Time step control").
enum class StepSizeRule {
  /// tau * sqrt(safety^2 tolerance / e_n): reacts to every fluctuation of the estimate.
  elementary,
  /// A PI controller (Gustafsson's form), tau * (safety^2 tolerance / e_n)^0.1 *
  /// (e_{n-1} / e_n)^0.1, with no growth in the step after a rejection: a smooth tau, so the
  /// estimate rarely overshoots. The gains keep the loop stable for estimates growing like
  /// tau^p for 2 <= p <= 6 (the usual 0.15 and 0.2 for p = 2 oscillate at p = 4, and in the
  /// fast phase of a run the estimate grows faster than tau^2: docs/benchmarks.md).
  pi,
};

struct TimeStepSettings {
  bool adaptive = false;
  StepSizeRule rule = StepSizeRule::elementary;  ///< adaptive: the step size update
  Real tau = 1e-3;          ///< the fixed step; the first step when adaptive
  Real tolerance = 1e-3;    ///< adaptive: allowed local error per step (max norm of phi and u)
  /// adaptive: u carries memory from step to step (a model with inertia), so the estimate
  /// compares its increments; without inertia u is a rate set by the state, and the estimate
  /// compares the material displacements tau u instead (see TimeStepController).
  bool velocity_is_state = true;
  Real tau_min = 1e-7;      ///< adaptive: smallest step; also the floor of failure retries
  Real tau_max = 1e-1;      ///< adaptive: largest step
  Real max_growth = 2;      ///< adaptive: tau grows by at most this factor per step
  Real max_shrink = 0.2;    ///< adaptive: tau shrinks by at most this factor per step
  Real safety = 0.9;        ///< adaptive: the proposal aims at safety * tolerance
  /// adaptive: after a mesh modification, at most this many steps are taken at the tau before
  /// it, unrejected, while the estimate is above the tolerance (mesh_modified())
  int settling_steps = 10;
  int max_retries = 3;      ///< a step that fails (solver, NaN, mesh) is retried this often ...
  Real retry_factor = 0.5;  ///< ... each time with tau times this factor
};

/// What the controller carries from step to step (saved in checkpoints).
struct TimeStepControllerState {
  Real tau = 0;              ///< the step proposed next
  Real previous_tau = 0;     ///< tau of the last accepted step (0 before the first)
  VecX previous_dphi;        ///< phi^{n-1} - phi^{n-2} of the last accepted step
  VecX previous_du;          ///< u^{n-1} - u^{n-2} of the last accepted step
  Real previous_error = 0;   ///< the estimate e of the last accepted step (0: none)
  /// Accepted steps still to come in which the solution settles on a modified mesh: taken at
  /// the tau before the modification and not rejected while the estimate exceeds the tolerance.
  int settling_steps = 0;
  /// The last judged step was rejected. Always false after an accepted step, hence not in
  /// checkpoints (which are written after accepted steps).
  bool after_rejection = false;
};

/// Estimates the local error of the first-order scheme by comparing each step's increments of
/// phi and of the velocity u with the linear extrapolation of the previous increments:
///   e = tau_n / (tau_n + tau_{n-1}) * max over x in {phi, u} of |dx_n - r dx_{n-1}|_inf,
/// r = tau_n / tau_{n-1} (the Milne estimate of backward Euler with a linear predictor, e ~
/// tau^2 x''/2). u matters on its own: with inertia it carries memory from step to step.
/// Without inertia (velocity_is_state false: the overdamped limit) u is not a state but the
/// rate of the material displacement, x = X with dx_n = tau_n u_n, so its term is
/// tau_n |du_n|_inf (~ tau^2 u'): the nodal u there changes in every step by an amount that does
/// not scale with tau (the BGN redistribution moves the nodes by one, and u, the algebraic
/// variable of a stiff implicit step, depends on tau itself), which the extrapolation of du
/// reads as an error that does not fall with tau and that drove tau to tau_min (docs/model.md
/// "Time step control"). The
/// node update Y^n does not enter: its tangential part is the mesh redistribution of the BGN
/// equations, which does not scale with tau (an estimate including it drove tau to tau_min in a
/// run), and its normal part is tau u.nu. The step is rejected if e > tolerance; the next tau is
/// tau times the factor of `rule` (after a rejection always the elementary one), clamped to
/// [max_shrink, max_growth] (to at most 1 for `pi` right after a rejection), within
/// [tau_min, tau_max]. Both rules settle where e = safety^2 tolerance.
class TimeStepController {
 public:
  explicit TimeStepController(TimeStepSettings settings);

  /// The length of the next step.
  Real tau() const { return state_.tau; }
  struct Verdict {
    bool accepted = true;
    Real error = 0;  ///< the estimate e (0 for a fixed step or the first step)
  };
  /// After a step of length `tau` from the fields `before` to `after`: accepts or rejects it and
  /// sets the next tau. A step at tau_min is always accepted.
  Verdict judge(const SurfaceFields& before, const SurfaceFields& after, Real tau);
  /// After a failed step of length `tau`: the tau to retry with, or 0 if retrying would go
  /// below tau_min.
  Real retry_tau(Real tau) const;
  /// The mesh was modified before the next step. The discrete solution then relaxes onto the
  /// new mesh's (phi and u move by the old mesh's discretization error) in a fast transient that
  /// the estimate reads as a time error, although cutting tau does not reduce it (measured after
  /// a band refinement: the same estimate at tau 1e-3 and 1e-4, 7 and 85 times the unrefined
  /// run's, decaying over 5 to 10 steps; docs/model.md). So the next steps keep the tau from
  /// before the modification and are accepted until the estimate is within the tolerance, for at
  /// most settling_steps steps; then the controller judges as before.
  void mesh_modified();

  const TimeStepSettings& settings() const { return settings_; }
  const TimeStepControllerState& state() const { return state_; }
  void restore(TimeStepControllerState state) { state_ = std::move(state); }

 private:
  Real step_factor(Real error, bool accepted) const;

  TimeStepSettings settings_;
  TimeStepControllerState state_;
};

}  // namespace vesicle
