// The overdamped limit measured (paper appendix "Derivation of the overdamped limit model",
// docs/model.md "The overdamped limit"): the full model with friction gamma = 1/delta and the
// rescaled parameters sigma = sigma~/delta, k = k~/delta, m = m~ delta (eps, H0, Re and the time
// unchanged) approaches the overdamped run of sigma~, k~, m~ as delta -> 0. Divided by gamma,
// its momentum equation is delta (d_t u + grad_w u) = -grad p~ - p~ H nu
// + (2 delta/Re) div sigma(u) - u + b~_T + b~_N with p~ = delta p and mu~ = delta mu: inertia
// and viscosity are O(delta), and so is the initial layer in which u rises from rest over the
// time delta, so the runs differ at first order in delta. The energies compare as
// delta (E_GL + E_H) of the full model against E_GL + E_H of the overdamped run.
// The case: the energy-law case of run_fixtures.hpp (shifted ellipsoid, level 2, eps 0.2,
// m~ 0.01, k~ 0.1, sigma~ 1) to t = 0.2 with tau = 0.0025 for both models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "common/observed_order.hpp"
#include "models/energies.hpp"
#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;
using testing::shifted_ellipsoid;

constexpr int kLevel = 2;
constexpr Real kTau = 0.0025;
constexpr Real kEnd = 0.2;

std::unique_ptr<Simulation> run(const SimulationSettings& s,
                                std::vector<Real>* kinetic_energies = nullptr) {
  auto simulation = std::make_unique<Simulation>(shifted_ellipsoid(kLevel), s);
  simulation->initialize();
  const int steps = static_cast<int>(std::lround(kEnd / s.tau));
  for (int n = 0; n < steps; ++n) {
    const StepDiagnostics& d = simulation->step();
    if (kinetic_energies) kinetic_energies->push_back(d.E_K);
  }
  return simulation;
}

SimulationSettings overdamped_settings(Real tau = kTau) {
  SimulationSettings s = coarse_settings(tau);
  s.linear_solver = "mumps";
  s.model.model = ReducedModel::overdamped;
  return s;
}

// The full model whose overdamped limit overdamped_settings() is.
SimulationSettings full_settings(Real delta, Real Re, Real tau = kTau) {
  const SimulationSettings od = overdamped_settings(tau);
  SimulationSettings s = od;
  s.model.model = ReducedModel::full;
  s.model.Re = Re;
  s.model.gamma = 1 / delta;
  s.model.sigma = od.model.sigma / delta;
  s.model.k = {od.model.k.f1 / delta, od.model.k.f2 / delta};
  s.model.m = od.model.m * delta;
  return s;
}

// Differences of a full-model run from the overdamped run at t = kEnd.
struct Difference {
  Real E = 0;    // |delta (E_GL + E_H) - (E_GL + E_H)_od|
  Real V = 0;    // |V - V_od|
  Real X = 0;    // max over the P2 nodes of |X - X_od| (the same mesh)
  Real phi = 0;  // ||phi - phi_od||_{L2} on the overdamped surface
};

struct Series {
  std::vector<Difference> d;
  std::vector<Real> orders(Real Difference::*e, const std::vector<Real>& deltas) const {
    std::vector<Real> v;
    for (const Difference& x : d) v.push_back(x.*e);
    return observed_orders(deltas, v);
  }
};

Series differences(const Simulation& od, const std::vector<Real>& deltas, Real Re) {
  const StepDiagnostics& r = od.diagnostics();
  Series series;
  for (const Real delta : deltas) {
    const std::unique_ptr<Simulation> full = run(full_settings(delta, Re));
    const StepDiagnostics& d = full->diagnostics();
    Difference e;
    e.E = std::abs(delta * (d.E_GL + d.E_H) - (r.E_GL + r.E_H));
    e.V = std::abs(d.volume - r.volume);
    e.X = (full->surface().geometry().nodes() - od.surface().geometry().nodes())
              .rowwise().norm().maxCoeff();
    e.phi = l2_norm(od.surface().geometry(), full->fields().phi - od.fields().phi);
    series.d.push_back(e);
    std::printf("Re %g, delta %g: delta E %.6f (od %.6f), V %.6f (od %.6f), E_K %.3f; |dE| %.3e "
                "|dV| %.3e max|dX| %.3e ||dphi|| %.3e\n",
                Re, delta, delta * (d.E_GL + d.E_H), r.E_GL + r.E_H, d.volume, r.volume, d.E_K,
                e.E, e.V, e.X, e.phi);
  }
  if (deltas.size() < 2) return series;
  for (const auto& [name, member] :
       {std::pair{"E", &Difference::E}, std::pair{"V", &Difference::V},
        std::pair{"X", &Difference::X}, std::pair{"phi", &Difference::phi}}) {
    const std::vector<Real> o = series.orders(member, deltas);
    std::printf("Re %g: observed order in delta of %s: %.3f, %.3f\n", Re, name, o[0], o[1]);
  }
  return series;
}

bool falling(const Series& s, Real Difference::*e) {
  for (std::size_t i = 1; i < s.d.size(); ++i) {
    if (!(s.d[i].*e < s.d[i - 1].*e)) return false;
  }
  return true;
}

// Re = 100 keeps the viscous term 2 delta/Re small against the friction, so what is measured
// is the O(delta) of inertia and the initial layer; Re = 1 shows how the viscous term slows
// the approach on this mesh. All delta >= tau: with delta << tau the full model at tau = 0.01
// is unstable (the next test); at tau = 0.0025 it is not, and delta = 1e-5 measures what is
// left as delta -> 0, the O(tau) difference of the two schemes (the full model's
// Cahn-Hilliard step transports phi by the lagged w^{n-1}, the overdamped step by w^n).
TEST(OverdampedLimit, FullModelApproachesTheOverdampedRunAtFirstOrderInDelta) {
  const std::vector<Real> deltas{0.03, 0.01, 0.003};
  const std::unique_ptr<Simulation> od = run(overdamped_settings());
  const Series inviscid = differences(*od, deltas, 100);
  const Series viscous = differences(*od, deltas, 1);
  const Difference floor = differences(*od, {1e-5}, 100).d[0];
  for (const auto member : {&Difference::E, &Difference::V, &Difference::X, &Difference::phi}) {
    EXPECT_TRUE(falling(inviscid, member));
    EXPECT_TRUE(falling(viscous, member));
  }
  // Order 1 within [0.8, 1.25]: measured 1.06, 1.03 (E), 1.02, 1.03 (V), 1.10, 1.03 (X).
  for (const auto member : {&Difference::E, &Difference::V, &Difference::X}) {
    for (const Real o : inviscid.orders(member, deltas)) {
      EXPECT_GT(o, 0.8);
      EXPECT_LT(o, 1.25);
    }
  }
  // phi: measured 0.67, 0.95; its first pair is pre-asymptotic (delta = 12 tau).
  const std::vector<Real> phi_orders = inviscid.orders(&Difference::phi, deltas);
  EXPECT_GT(phi_orders[1], 0.8);
  EXPECT_LT(phi_orders[1], 1.25);
  // The schemes' difference: measured |dE| 5.2e-5, |dV| 2.8e-5, max |dX| 3.5e-5, ||dphi|| 1.3e-4,
  // 2 % to 11 % of those at delta = 0.003, which is why phi's last order is below 1.
  for (const auto member : {&Difference::E, &Difference::V, &Difference::X, &Difference::phi}) {
    EXPECT_LT(floor.*member, 0.2 * (inviscid.d.back().*member));
  }
  // With Re = 1 the difference of phi at delta = 0.003 is 9.7 times that of Re = 100 (measured
  // 1.13e-2 against 1.17e-3), the orders 0.21, 0.40.
  EXPECT_GT(viscous.d.back().phi, 3 * inviscid.d.back().phi);
}

// What the comparison above avoids: at tau = 0.01 and delta = tau/10 the full model's step is
// unstable on this case. Its Cahn-Hilliard step transports phi by the lagged w^{n-1}; without
// inertia that lag makes the scheme unstable (docs/model.md "The overdamped limit", why the
// overdamped step solves Cahn-Hilliard in its flow system), and delta (u^n - u^{n-1})/tau is
// what damps it.
TEST(OverdampedLimit, FullModelWithFrictionTimeFarBelowTauIsUnstable) {
  const Real tau = 0.01;
  Real growth[2];  // E_K(0.2) / E_K(0.1)
  int i = 0;
  for (const Real delta : {0.003, 0.001}) {
    std::vector<Real> E_K;
    run(full_settings(delta, 100, tau), &E_K);
    const Real half = E_K[E_K.size() / 2 - 1];
    growth[i++] = E_K.back() / half;
    std::printf("tau %.4f delta %.4f: E_K at t = 0.1, 0.2: %.4f, %.4f; last step's factor %.3f\n",
                tau, delta, half, E_K.back(), E_K.back() / E_K[E_K.size() - 2]);
  }
  // delta = 0.3 tau: the flow decays as in the stable runs (measured 0.750 -> 0.527).
  EXPECT_LT(growth[0], 1.0);
  // delta = 0.1 tau: E_K grows geometrically, 1.45 per step at the end (0.851 -> 7.27).
  EXPECT_GT(growth[1], 4.0);
}

}  // namespace
}  // namespace vesicle
