// The step size controller on fields with a known time dependence: the error estimate is the
// one of backward Euler, the step settles where the estimate meets the tolerance, rejections
// and retries follow the settings.
#include "time/time_step_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace vesicle {
namespace {

// phi(t) = a t^2 at one node (phi'' = 2a), no surface motion.
SurfaceFields at(Real a, Real t) {
  SurfaceFields f;
  f.phi = VecX::Constant(1, a * t * t);
  return f;
}

TimeStepSettings adaptive(Real tau, Real tolerance) {
  TimeStepSettings s;
  s.adaptive = true;
  s.tau = tau;
  s.tolerance = tolerance;
  return s;
}

TEST(TimeStepController, FixedStepKeepsTauAndAcceptsEverything) {
  TimeStepSettings s;
  s.tau = 0.01;
  TimeStepController c(s);
  for (int n = 0; n < 3; ++n) {
    const auto v = c.judge(at(1e6, n * 0.01), at(1e6, (n + 1) * 0.01), 0.01);
    EXPECT_TRUE(v.accepted);
    EXPECT_EQ(c.tau(), 0.01);
  }
  EXPECT_EQ(c.retry_tau(0.01), 0.005);
}

// For x = a t^2 the estimate tau/(tau+tau') |dx_n - r dx_{n-1}| is exactly a tau^2 (= the local
// error tau^2 x''/2 of backward Euler) for equal steps.
TEST(TimeStepController, EstimateIsTheBackwardEulerLocalError) {
  const Real a = 3.0, tau = 0.01;
  TimeStepController c(adaptive(tau, 1.0));
  EXPECT_EQ(c.judge(at(a, 0), at(a, tau), tau).error, 0.0);  // first step: nothing to compare
  const auto v = c.judge(at(a, tau), at(a, 2 * tau), tau);
  EXPECT_NEAR(v.error, a * tau * tau, 1e-15);
  // Unequal steps: tau_n = 2 tau_{n-1}: dx_n - r dx_{n-1} = a (tau_n^2 + tau_n tau_{n-1}).
  const auto w = c.judge(at(a, 2 * tau), at(a, 4 * tau), 2 * tau);
  EXPECT_NEAR(w.error, (2.0 / 3.0) * a * (4 * tau * tau + 2 * tau * tau), 1e-14);
}

// A mesh modification before step 3 starts a transient on top of phi = a t^2: phi is shifted
// by delta q^k at step 3 + k (the solution settling on the new mesh, decaying by q per step,
// whatever tau). Judged by extrapolation the steps are rejected with estimates of order
// delta / 2, and cutting tau would not lower them. After mesh_modified() the steps keep tau and
// are accepted while the estimate is above the tolerance; the first one within it ends the
// settling, and from then on the controller judges (and grows tau) as before. A transient that
// outlasts settling_steps is judged again after them.
TEST(TimeStepController, TheStepsAfterAMeshModificationSettleAtTheirTau) {
  const Real a = 0.3, tau = 0.01, delta = 0.05, q = 0.5, tolerance = 1e-3;
  // The shift k steps after the modification (none before it), and phi at time t.
  const auto shift = [&](int k) { return k < 0 ? 0.0 : delta * std::pow(q, k); };
  const auto settling = [&](Real t, int k) {
    SurfaceFields f = at(a, t);
    f.phi.array() += shift(k);
    return f;
  };
  for (const bool told : {false, true}) {
    TimeStepController c(adaptive(tau, tolerance));
    c.judge(at(a, 0), at(a, tau), tau);
    c.judge(at(a, tau), at(a, 2 * tau), tau);
    const Real T = c.tau();  // grown: the estimate a tau^2 is far below the tolerance
    if (told) c.mesh_modified();
    const auto first = c.judge(at(a, 2 * tau), settling(2 * tau + T, 0), T);
    if (!told) {
      EXPECT_FALSE(first.accepted);
      continue;
    }
    // The modified mesh has nothing to extrapolate from; then the transient is measured.
    EXPECT_TRUE(first.accepted);
    EXPECT_EQ(first.error, 0.0);
    int k = 1;
    Real error = 0;
    for (; k <= 10; ++k) {
      const Real t = 2 * tau + k * T;
      const auto v = c.judge(settling(t, k - 1), settling(t + T, k), c.tau());
      // |d_n - d_{n-1}| / 2 for equal steps T.
      error = 0.5 * std::abs(2 * a * T * T + shift(k) - 2 * shift(k - 1) + shift(k - 2));
      EXPECT_NEAR(v.error, error, 1e-12);
      EXPECT_TRUE(v.accepted) << k;
      if (v.error <= tolerance) break;
      EXPECT_EQ(c.tau(), T) << "tau is kept while the solution settles";
    }
    EXPECT_EQ(k, 5);  // a T^2 + 6.25e-3 q^(k-2): 3.2e-3, 1.7e-3, 9.0e-4 for k = 3, 4, 5
    EXPECT_NEAR(c.tau(), T * std::sqrt(0.81 * tolerance / error), 1e-15)
        << "judged again: the elementary rule";
  }
  // A transient longer than settling_steps: the step after them is judged and rejected.
  TimeStepSettings s = adaptive(tau, tolerance);
  s.settling_steps = 3;
  TimeStepController c(s);
  c.judge(at(a, 0), at(a, tau), tau);
  c.judge(at(a, tau), at(a, 2 * tau), tau);
  c.mesh_modified();
  const auto jolt = [&](Real t, int k) {
    SurfaceFields f = at(a, t);
    f.phi.array() += 0.1 * k;  // a drift of 0.1 per step, no decay
    return f;
  };
  c.judge(at(a, 2 * tau), jolt(3 * tau, 1), tau);
  EXPECT_TRUE(c.judge(jolt(3 * tau, 1), jolt(4 * tau, 3), tau).accepted);
  EXPECT_TRUE(c.judge(jolt(4 * tau, 3), jolt(5 * tau, 6), tau).accepted);
  EXPECT_FALSE(c.judge(jolt(5 * tau, 6), jolt(6 * tau, 10), tau).accepted);
}

TEST(TimeStepController, StepSettlesWhereTheEstimateMeetsTheTolerance) {
  const Real a = 2.0, tolerance = 1e-4;
  TimeStepSettings s = adaptive(1e-4, tolerance);
  s.tau_max = 1.0;
  TimeStepController c(s);
  Real t = 0;
  SurfaceFields before = at(a, t);
  int rejected = 0;
  for (int n = 0; n < 60; ++n) {
    const Real tau = c.tau();
    const SurfaceFields after = at(a, t + tau);
    if (c.judge(before, after, tau).accepted) {
      t += tau;
      before = after;
    } else {
      ++rejected;
    }
  }
  // a tau^2 = safety^2 tolerance at the fixed point.
  EXPECT_NEAR(c.tau(), 0.9 * std::sqrt(tolerance / a), 1e-3 * c.tau());
  EXPECT_EQ(rejected, 0);  // growth limited to 2x from below: never overshoots
}

TEST(TimeStepController, TooLargeStepIsRejectedAndShrunkAtMostByMaxShrink) {
  TimeStepController c(adaptive(0.1, 1e-6));
  c.judge(at(1, 0), at(1, 0.1), 0.1);
  const auto v = c.judge(at(1, 0.1), at(1, 0.2), 0.1);
  EXPECT_FALSE(v.accepted);
  EXPECT_NEAR(c.tau(), 0.1 * 0.2, 1e-15);  // the proposal 0.9 sqrt(1e-6/1e-2) 0.1 is below
}

TEST(TimeStepController, BoundsHoldAndStepAtTauMinIsAccepted) {
  TimeStepSettings s = adaptive(1e-3, 1e-12);
  s.tau_min = 1e-3;
  TimeStepController c(s);
  c.judge(at(1, 0), at(1, 1e-3), 1e-3);
  EXPECT_TRUE(c.judge(at(1, 1e-3), at(1, 2e-3), 1e-3).accepted);
  EXPECT_EQ(c.tau(), 1e-3);
  EXPECT_EQ(c.retry_tau(1e-3), 0.0);  // below tau_min: give up
}

// The node update is left out: its tangential part (mesh redistribution) does not scale with
// tau, and at tau_min it kept the estimate above the tolerance.
TEST(TimeStepController, NodeMotionDoesNotCount) {
  TimeStepController c(adaptive(0.01, 1.0));
  SurfaceFields f0, f1, f2;
  f0.phi = f1.phi = f2.phi = VecX::Zero(2);
  f0.Y = VecX::Zero(6);
  f1.Y = VecX::Constant(6, 1e-3);
  f2.Y = VecX::Constant(6, 3e-3);
  c.judge(f0, f1, 0.01);
  EXPECT_EQ(c.judge(f1, f2, 0.01).error, 0.0);
}

// The velocity carries memory through inertia: its error counts even where phi and X are still
// (without it, long steps damped E_K by 20 % against a small fixed step, docs/benchmarks.md).
TEST(TimeStepController, VelocityCountsLikePhi) {
  TimeStepController c(adaptive(0.01, 1.0));
  SurfaceFields f[3];
  for (int n = 0; n < 3; ++n) {
    f[n].phi = VecX::Zero(2);
    f[n].u = VecX::Constant(6, 5.0 * (n * 0.01) * (n * 0.01));  // u = b t^2, b = 5
  }
  c.judge(f[0], f[1], 0.01);
  EXPECT_NEAR(c.judge(f[1], f[2], 0.01).error, 5.0 * 0.01 * 0.01, 1e-15);
}

// Without inertia (the overdamped limit) u is the rate of the material displacement X: for
// u = b t, X = b t^2 / 2, the estimate is backward Euler's local error of X, tau^2 b / 2. A
// jump c of u in every step that does not scale with tau (what the BGN redistribution adds to
// the overdamped u) counts as tau c, vanishing with tau, where the increments of u would give
// the step-size independent w |c - r c|.
TEST(TimeStepController, WithoutInertiaTheVelocityCountsAsTheDisplacementRate) {
  TimeStepSettings s = adaptive(0.01, 1.0);
  s.velocity_is_state = false;
  TimeStepController c(s);
  SurfaceFields f[3];
  for (int n = 0; n < 3; ++n) {
    f[n].phi = VecX::Zero(2);
    f[n].u = VecX::Constant(6, 5.0 * n * 0.01);  // u = b t, b = 5
  }
  c.judge(f[0], f[1], 0.01);
  EXPECT_NEAR(c.judge(f[1], f[2], 0.01).error, 5.0 * 0.01 * 0.01 / 2, 1e-15);
  for (const Real tau : {1e-3, 1e-6}) {
    TimeStepSettings at_tau = adaptive(tau, 1.0);
    at_tau.tau_min = 1e-9;
    TimeStepController by_velocity(at_tau);
    at_tau.velocity_is_state = false;
    TimeStepController by_displacement(at_tau);
    for (int n = 0; n < 3; ++n) f[n].u = VecX::Constant(6, 0.1 * n);  // c = 0.1 per step
    by_velocity.judge(f[0], f[1], tau);
    by_displacement.judge(f[0], f[1], tau);
    // The second step is twice as long (r = 2): w = 2/3.
    EXPECT_NEAR(by_velocity.judge(f[1], f[2], 2 * tau).error, 2.0 / 3 * 0.1, 1e-15);
    EXPECT_NEAR(by_displacement.judge(f[1], f[2], 2 * tau).error, 2.0 / 3 * 2 * tau * 0.1,
                1e-15);
  }
}

// A problem whose error estimate grows like C tau^4 rather than tau^2, as it does in the fast
// phase of a run (docs/benchmarks.md, "Adaptive time step"): each step's increment of phi is
// the extrapolation of the last accepted one plus a defect that makes e = C tau^4 exactly.
// Runs `accepted_steps` accepted steps from tau = 1e-4; returns the rejected attempts.
int rejections_at_quartic_error(StepSizeRule rule, int accepted_steps) {
  const Real C = 1e4;
  TimeStepSettings s = adaptive(1e-4, 1e-4);
  s.rule = rule;
  s.tau_max = 1.0;
  TimeStepController c(s);
  SurfaceFields before;
  before.phi = VecX::Constant(1, 0.0);
  Real previous_tau = 0, previous_dphi = 0;
  int rejected = 0;
  for (int n = 0; n < accepted_steps;) {
    const Real tau = c.tau();
    SurfaceFields after = before;
    const Real dphi = previous_tau == 0 ? tau : tau / previous_tau * previous_dphi +
                                                    (tau + previous_tau) / tau * C * std::pow(tau, 4);
    after.phi[0] += dphi;
    if (c.judge(before, after, tau).accepted) {
      before = after;
      previous_tau = tau;
      previous_dphi = dphi;
      ++n;
    } else {
      ++rejected;
    }
  }
  return rejected;
}

// The elementary rule assumes e ~ tau^2: it doubles tau, the estimate grows 16-fold, the step is
// rejected, and so on every other step. The PI rule settles the step instead.
TEST(TimeStepController, PiRuleSettlesWhereTheElementaryRuleKeepsRejecting) {
  const int elementary = rejections_at_quartic_error(StepSizeRule::elementary, 200);
  const int pi = rejections_at_quartic_error(StepSizeRule::pi, 200);
  EXPECT_GT(elementary, 150);
  EXPECT_EQ(pi, 0);
}

// After a rejection the PI rule does not grow the step that follows, however small its estimate.
TEST(TimeStepController, PiRuleDoesNotGrowRightAfterARejection) {
  TimeStepSettings s = adaptive(0.1, 1e-6);
  s.rule = StepSizeRule::pi;
  TimeStepController c(s);
  c.judge(at(1, 0), at(1, 0.1), 0.1);  // increment 0.01
  EXPECT_FALSE(c.judge(at(1, 0.1), at(1, 0.2), 0.1).accepted);
  const Real retry = c.tau();
  ASSERT_NEAR(retry, 0.02, 1e-15);
  // Increments on the linear extrapolation of the last accepted one: estimate 0, which would
  // allow max_growth.
  SurfaceFields from = at(1, 0.1), to = from;
  to.phi[0] += 0.01 * retry / 0.1;
  EXPECT_TRUE(c.judge(from, to, retry).accepted);
  EXPECT_EQ(c.tau(), retry);
  from = to;
  to.phi[0] += 0.01 * retry / 0.1;
  EXPECT_TRUE(c.judge(from, to, retry).accepted);
  EXPECT_EQ(c.tau(), 2 * retry);  // growth again from the second accepted step on
}

TEST(TimeStepController, InconsistentSettingsAreRefused) {
  TimeStepSettings s = adaptive(1e-3, 1e-3);
  s.tau_max = 1e-4;
  EXPECT_THROW(TimeStepController{s}, Error);
  s = adaptive(1e-3, 0);
  EXPECT_THROW(TimeStepController{s}, Error);
}

}  // namespace
}  // namespace vesicle
