#include "time/time_step_controller.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace vesicle {

TimeStepController::TimeStepController(TimeStepSettings settings) : settings_(settings) {
  const TimeStepSettings& s = settings_;
  VESICLE_CHECK(s.tau > 0, "time step tau must be > 0, got " << s.tau);
  VESICLE_CHECK(s.retry_factor > 0 && s.retry_factor < 1,
                "retry_factor must be in (0, 1), got " << s.retry_factor);
  if (s.adaptive) {
    VESICLE_CHECK(s.tolerance > 0, "time step tolerance must be > 0, got " << s.tolerance);
    VESICLE_CHECK(0 < s.tau_min && s.tau_min <= s.tau && s.tau <= s.tau_max,
                  "time steps must satisfy 0 < tau_min <= tau <= tau_max, got "
                      << s.tau_min << ", " << s.tau << ", " << s.tau_max);
    VESICLE_CHECK(s.max_growth >= 1 && s.max_shrink > 0 && s.max_shrink <= 1,
                  "need max_growth >= 1 and 0 < max_shrink <= 1, got " << s.max_growth << ", "
                                                                         << s.max_shrink);
    VESICLE_CHECK(s.settling_steps >= 0, "settling_steps must be >= 0, got " << s.settling_steps);
  }
  state_.tau = s.tau;
}

namespace {
/// |d_n - r d_{n-1}|_inf; 0 when there is no previous increment of the same size (a field the
/// model does not evolve).
Real extrapolation_defect(const VecX& d, const VecX& previous, Real r) {
  if (d.size() == 0 || previous.size() != d.size()) return 0;
  return (d - r * previous).lpNorm<Eigen::Infinity>();
}
}  // namespace

TimeStepController::Verdict TimeStepController::judge(const SurfaceFields& before,
                                                      const SurfaceFields& after, Real tau) {
  const TimeStepSettings& s = settings_;
  const VecX dphi = after.phi - before.phi;
  const VecX du = after.u - before.u;
  Verdict verdict;
  if (!s.adaptive) {
    state_.tau = s.tau;
  } else if (state_.previous_tau == 0 || state_.previous_dphi.size() != dphi.size() ||
             state_.previous_du.size() != du.size()) {
    state_.tau = tau;  // nothing to extrapolate from yet, or not since a mesh modification
  } else {
    const Real r = tau / state_.previous_tau;
    // Without inertia the material displacement tau u takes u's place: tau_n u_n - r tau_{n-1}
    // u_{n-1} = tau_n du_n.
    const Real defect_u = s.velocity_is_state ? extrapolation_defect(du, state_.previous_du, r)
                                              : tau * du.lpNorm<Eigen::Infinity>();
    const Real defect = std::max(extrapolation_defect(dphi, state_.previous_dphi, r), defect_u);
    verdict.error = tau / (tau + state_.previous_tau) * defect;
    if (state_.settling_steps > 0 && verdict.error > s.tolerance) {
      state_.tau = tau;
    } else {
      state_.settling_steps = 0;
      verdict.accepted = verdict.error <= s.tolerance || tau <= s.tau_min * (1 + 1e-12);
      state_.tau =
          std::clamp(tau * step_factor(verdict.error, verdict.accepted), s.tau_min, s.tau_max);
    }
  }
  state_.after_rejection = !verdict.accepted;
  if (verdict.accepted) {
    state_.previous_tau = tau;
    state_.previous_error = verdict.error;
    state_.previous_dphi = dphi;
    state_.previous_du = du;
    if (state_.settling_steps > 0) --state_.settling_steps;
  }
  return verdict;
}

void TimeStepController::mesh_modified() {
  state_.previous_dphi.resize(0);
  state_.previous_du.resize(0);
  state_.settling_steps = settings_.settling_steps;
}

Real TimeStepController::step_factor(Real error, bool accepted) const {
  const TimeStepSettings& s = settings_;
  const bool pi = s.rule == StepSizeRule::pi;
  const Real growth = pi && state_.after_rejection ? 1.0 : s.max_growth;
  if (error == 0) return growth;
  const Real target = s.safety * s.safety * s.tolerance;
  // The PI update needs the previous estimate; a rejected step is cut by the elementary rule.
  const Real factor = pi && accepted && state_.previous_error > 0
                          ? std::pow(target / error, 0.1) *
                                std::pow(state_.previous_error / error, 0.1)
                          : std::sqrt(target / error);
  return std::clamp(factor, s.max_shrink, growth);
}

Real TimeStepController::retry_tau(Real tau) const {
  const Real smaller = tau * settings_.retry_factor;
  return smaller >= settings_.tau_min ? smaller : 0.0;
}

}  // namespace vesicle
