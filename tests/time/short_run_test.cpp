// A short run of the full model on a coarse mesh: the total energy does not increase at any
// step, and the mesh redistribution keeps the triangulation's minimum angle bounded
// (MODEL.md 3.3: BGN keeps the mesh regular, proven only for P1, a heuristic for P2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "models/rigid_motion.hpp"
#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;
using testing::run_steps;
using testing::shifted_ellipsoid;

// Full model, level 2, 20 steps of tau = 0.01 (t = 0.2): the furrow of the line tension forms
// while the ellipsoid relaxes.
TEST(ShortRun, TotalEnergyDoesNotIncrease) {
  const std::vector<StepDiagnostics> d = run_steps(shifted_ellipsoid(2), coarse_settings(0.01), 20);
  for (std::size_t n = 1; n < d.size(); ++n) {
    // E^n - E^{n-1} = tau (r^n - D^n). The residual r^n of this scheme is O(tau + h) and
    // negative here (the numerical dissipation of backward Euler adds to D^n, see
    // energy_law_test.cpp), so the energy must decrease strictly: no tolerance beyond round-off
    // (1e-12 of E^0) is needed, and none is given.
    EXPECT_LT(d[n].E_total, d[n - 1].E_total + 1e-12 * d[0].E_total)
        << "step " << n << ": E = " << d[n].E_total << ", previous " << d[n - 1].E_total;
    // The energy drops by at least the part tau D^n (1 - |r^n|/D^n) the balance guarantees; a
    // change of E far below tau D^n would mean the dissipation is not paid by the energy.
    EXPECT_GT(d[n - 1].E_total - d[n].E_total, 0.5 * d[n].tau * d[n].dissipation) << "step " << n;
  }
  std::printf("level 2, 20 steps of 0.01: E_total %.8f -> %.8f (E_K %.3e, E_GL %.6f, E_H %.6f)\n",
              d[0].E_total, d.back().E_total, d.back().E_K, d.back().E_GL, d.back().E_H);
}

// The energy split of diagnostics.csv: the stage rates add up to (E^n - E^{n-1})/tau, each
// stage does something on a moving surface with a phase field, and on a fixed surface the
// curvature, normal motion and redistribution stages are exactly zero.
TEST(ShortRun, EnergySplitAddsUpAndVanishesWhereNothingMoves) {
  const auto total_rate = [](const StepDiagnostics& s) {
    return s.E_rate_ch + s.E_rate_kinetic + s.E_rate_curvature + s.E_rate_normal +
           s.E_rate_redistribution;
  };
  const std::vector<StepDiagnostics> d = run_steps(shifted_ellipsoid(2), coarse_settings(0.01), 5);
  for (std::size_t n = 1; n < d.size(); ++n) {
    const Real rate = (d[n].E_total - d[n - 1].E_total) / d[n].tau;
    const Real scale = std::max({std::abs(d[n].E_rate_ch), std::abs(d[n].E_rate_kinetic),
                                 std::abs(d[n].E_rate_curvature), std::abs(d[n].E_rate_normal),
                                 std::abs(d[n].E_rate_redistribution)});
    EXPECT_LT(std::abs(total_rate(d[n]) - rate), 1e-10 * scale) << "step " << n;
    EXPECT_GT(std::min({std::abs(d[n].E_rate_ch), std::abs(d[n].E_rate_kinetic),
                        std::abs(d[n].E_rate_curvature), std::abs(d[n].E_rate_normal),
                        std::abs(d[n].E_rate_redistribution)}),
              0.0)
        << "step " << n;
    EXPECT_GT(d[n].max_redistribution, 0.0);
  }
  SimulationSettings fixed = coarse_settings(0.01);
  fixed.model.model = ReducedModel::stationary_two_phase;
  for (const StepDiagnostics& s : run_steps(shifted_ellipsoid(2), fixed, 3)) {
    EXPECT_EQ(s.E_rate_curvature, 0.0);
    EXPECT_EQ(s.E_rate_normal, 0.0);
    EXPECT_EQ(s.E_rate_redistribution, 0.0);
    EXPECT_EQ(s.max_redistribution, 0.0);
  }
}

// The E_H part of the energy split: with phase-dependent k the Cahn-Hilliard, curvature, normal
// and redistribution stages of E_H add up to (E_H^n - E_H^{n-1})/tau, and the per-phase columns
// to E_H; with constant k and H0 = 0 the phase field does not enter E_H, so its Cahn-Hilliard
// stage is exactly zero.
TEST(ShortRun, HelfrichPartOfTheEnergySplitAddsUp) {
  for (const bool phase_dependent : {true, false}) {
    SimulationSettings settings = coarse_settings(0.01);
    if (phase_dependent) settings.model.k = {0.02, 0.5};
    const std::vector<StepDiagnostics> d = run_steps(shifted_ellipsoid(2), settings, 5);
    for (std::size_t n = 1; n < d.size(); ++n) {
      const StepDiagnostics& s = d[n];
      const Real rate = (s.E_H - d[n - 1].E_H) / s.tau;
      const Real stages =
          s.E_H_rate_ch + s.E_rate_curvature + s.E_H_rate_normal + s.E_H_rate_redistribution;
      const Real scale = std::max({std::abs(s.E_H_rate_ch), std::abs(s.E_rate_curvature),
                                   std::abs(s.E_H_rate_normal),
                                   std::abs(s.E_H_rate_redistribution)});
      EXPECT_LT(std::abs(stages - rate), 1e-10 * scale) << "step " << n;
      EXPECT_NEAR(s.E_H_phase_minus + s.E_H_phase_plus, s.E_H, 1e-13 * s.E_H) << "step " << n;
      if (phase_dependent) {
        EXPECT_NE(s.E_H_rate_ch, 0.0) << "step " << n;
        EXPECT_NE(s.E_H_rate_normal, 0.0) << "step " << n;
      } else {
        EXPECT_EQ(s.E_H_rate_ch, 0.0) << "step " << n;
      }
    }
  }
}

// Minimum angle of the vertex triangulation over 20 steps of tau = 0.01 (t = 0.2), level 2, on
// the shifted ellipsoid and on the unit sphere (the default example's surface; phi0 there
// forms a symmetric furrow at the equator).
TEST(ShortRun, MinimumAngleStaysBounded) {
  for (const bool sphere : {false, true}) {
    const std::vector<StepDiagnostics> d = run_steps(
        sphere ? make_icosphere(2) : shifted_ellipsoid(2), coarse_settings(0.01), 20);
    Real lowest = d[0].min_angle;
    for (const StepDiagnostics& s : d) lowest = std::min(lowest, s.min_angle);
    std::printf("%s, level 2, 20 steps of 0.01: min angle initial (after pre-relaxation) %.2f, "
                "lowest %.2f, final %.2f degrees\n",
                sphere ? "unit sphere" : "shifted ellipsoid", d[0].min_angle, lowest,
                d.back().min_angle);
    // Measured: ellipsoid 40.89 -> lowest 40.89 (it rises to 40.99), sphere 54.39 -> 52.89.
    // 20 degrees is still a usable P2 mesh; a loss of more than 3 degrees in 0.2 time units
    // would be a redistribution that degrades the mesh quickly. (Over longer runs the sphere's
    // minimum angle keeps falling as the furrow deepens, about 10 degrees per time unit at
    // this resolution: 34.6 degrees at t = 2; see docs/model_validation_notes.md.)
    EXPECT_GT(lowest, 20.0);
    EXPECT_GT(lowest, d[0].min_angle - 3.0);
  }
}

// Momenta over 20 steps of tau = 0.01 on level 2, with an initial rotation about the z axis
// (the shifted ellipsoid is not axisymmetric and off the axis: the start has momentum and
// angular momentum, and the rotation drives a flow) and with friction. With conserve_momentum
// the momenta of u^n on S^{n-1}, where step n was solved, are those of u^0 times the friction
// decay, to round-off; without it the net force and torque of the discrete forces add to them.
TEST(ShortRun, MomentaChangeOnlyByFriction) {
  Real error[2][2];  // [conserve][linear, angular], relative to the initial momenta
  for (const bool conserve : {false, true}) {
    SimulationSettings settings = coarse_settings(0.01);
    settings.initial_rotation = 0.5;
    settings.model.gamma = 1.0;
    settings.model.conserve_momentum = conserve;
    Simulation simulation(shifted_ellipsoid(2), settings);
    simulation.initialize();
    const Momenta m0 = momenta(simulation.surface().geometry(), simulation.fields().u);
    Real decay = 1;
    error[conserve][0] = error[conserve][1] = 0;
    for (int n = 1; n <= 20; ++n) {
      const DiscreteSurface& surface = simulation.surface();
      const SurfaceGeometry before(surface.mesh(), surface.geometry().nodes(),
                                   triangle_quadrature(settings.quadrature_degree));
      simulation.step();
      decay /= 1 + settings.model.gamma * settings.tau;
      const Momenta m = momenta(before, simulation.fields().u);
      error[conserve][0] = std::max(error[conserve][0],
                                    (m.linear - decay * m0.linear).norm() / m0.linear.norm());
      error[conserve][1] = std::max(error[conserve][1],
                                    (m.angular - decay * m0.angular).norm() / m0.angular.norm());
    }
    std::printf("conserve_momentum %d: |P^0| %.4f |L^0| %.4f, max relative error of P^n %.3e, "
                "of L^n %.3e\n",
                conserve, m0.linear.norm(), m0.angular.norm(), error[conserve][0],
                error[conserve][1]);
  }
  EXPECT_LT(std::max(error[1][0], error[1][1]), 1e-12);
  EXPECT_GT(std::min(error[0][0], error[0][1]), 1e-6);  // there is something to conserve
}

}  // namespace
}  // namespace vesicle
