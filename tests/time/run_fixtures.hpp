#pragma once
// Shared set-ups of the time-stepping tests: small surfaces and parameters for which the
// interface is resolved on coarse icospheres (MODEL.md 3.3 "Resolution"), and a helper that
// runs a Simulation and keeps every step's diagnostics.
#include <cmath>
#include <cstdio>
#include <vector>

#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "time/simulation.hpp"

namespace vesicle::testing {

/// The ellipsoid (x/1.2)^2 + y^2 + (z/0.8)^2 = 1 of make_ellipsoid(level, ...), translated by
/// +0.3 along x. With phi0 = tanh(alpha x) the interface x = 0 is then a non-geodesic curve
/// off the centre: the Cahn-Hilliard step moves it, the bending force moves the surface through
/// it, and int phi != 0 (phi0 on a surface symmetric in x would keep int phi = 0 by symmetry
/// alone, MODEL.md 7).
inline SurfaceMeshData shifted_ellipsoid(int level) {
  SurfaceMeshData data = make_ellipsoid(level, 1.2, 1.0, 0.8);
  data.nodes.col(0).array() += 0.3;
  return data;
}

/// Largest flat edge of the vertex triangulation (the mesh size h).
inline Real mesh_size(const SurfaceMeshData& data) {
  return mesh_quality(data.mesh, data.nodes).max_edge_length;
}

/// The full model at a resolvable interface width: eps = 0.2 (P2 node spacing 0.13 on level 2,
/// 0.065 on level 3), m = 0.01, Re = 1, k = 0.1, H0 = 0, gamma = 0, and phi0 with the
/// equilibrium steepness alpha = 1 / (sqrt 2 eps), so there is no sharp initial transient.
inline SimulationSettings coarse_settings(Real tau, bool gl_normal_force = true) {
  SimulationSettings s;
  s.model.eps = 0.2;
  s.model.m = 0.01;
  s.model.Re = 1.0;
  s.model.k = {0.1, 0.1};
  s.model.gl_normal_force = gl_normal_force;
  s.initial_phase = InitialPhase::phi0;
  s.alpha = 1.0 / (std::sqrt(2.0) * s.model.eps);
  s.tau = tau;
  s.linear_solver = "umfpack";
  return s;
}

/// Runs `steps` steps; element 0 is the initial state, element n the diagnostics of step n.
inline std::vector<StepDiagnostics> run_steps(Simulation& simulation, int steps) {
  std::vector<StepDiagnostics> d{simulation.initialize()};
  for (int n = 0; n < steps; ++n) d.push_back(simulation.step());
  return d;
}

inline std::vector<StepDiagnostics> run_steps(SurfaceMeshData surface,
                                              const SimulationSettings& settings, int steps) {
  Simulation simulation(std::move(surface), settings);
  return run_steps(simulation, steps);
}

/// mean |r^n| / mean D^n over the steps n with t^n > t_start (after the initial transient).
inline Real relative_energy_residual(const std::vector<StepDiagnostics>& d, Real t_start) {
  Real r = 0, D = 0;
  for (std::size_t n = 1; n < d.size(); ++n) {
    if (d[n].t <= t_start + 1e-12) continue;
    r += std::abs(d[n].energy_residual);
    D += d[n].dissipation;
  }
  return r / D;
}

}  // namespace vesicle::testing
