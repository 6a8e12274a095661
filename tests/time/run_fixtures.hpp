#pragma once
// Shared set-ups of the time-stepping tests: small surfaces and parameters for which the
// interface is resolved on coarse icospheres (MODEL.md 3.3 "Resolution"), and a helper that
// runs a Simulation and keeps every step's diagnostics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/material_functions.hpp"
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

/// `s` with phi0 of width eps at its equilibrium steepness on a sphere rotating about z at omega,
/// the incremental redistribution, 10 relaxation solves, and the mesh adapted every `interval`
/// steps to a band (with `buffer_layers`) of elements below interface_h, up to generation 2: the
/// interface moves across the mesh and the band follows it.
inline SimulationSettings rotating_with_adaptation(SimulationSettings s, Real eps, Real omega,
                                                   int interval, int buffer_layers,
                                                   Real interface_h) {
  s.model.eps = eps;
  s.alpha = 1.0 / (std::sqrt(2.0) * eps);
  s.model.redistribution = MeshRedistribution::incremental;
  s.initial_rotation = omega;
  s.relax_max_iterations = 10;
  MeshAdaptationSettings a;
  a.interval = interval;
  a.marking.buffer_layers = buffer_layers;
  a.marking.interface_h = interface_h;
  a.marking.curvature_bound = 1;
  a.marking.max_generation = 2;
  a.marking.min_angle_degrees = 15;
  s.adaptation = a;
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

/// Bounding-box extent ratio max/min over the three axes: 1 for a sphere.
inline Real axis_ratio(const Points& x) {
  const Vec3 extent = (x.colwise().maxCoeff() - x.colwise().minCoeff()).transpose();
  return extent.maxCoeff() / extent.minCoeff();
}

/// The spheroid of reduced volume v (spheroid_semi_axes) on an icosphere of this level.
inline SurfaceMeshData spheroid(Real v, SpheroidShape shape, int level) {
  const Vec3 axes = spheroid_semi_axes(v, shape);
  return make_ellipsoid(level, axes[0], axes[1], axes[2]);
}

/// Of a run with or without volume_constraint.
struct Drifts {
  Real volume = 0, area = 0;  // max over the steps of |X^n - X^0| / X^0
  Real energy_residual = 0;   // mean |r^n| / mean D^n after the transient
  Real osmotic_power = 0;     // max |lambda int u . nu| / D^n
};

inline Drifts volume_drifts(const std::vector<StepDiagnostics>& d, Real judge_from) {
  Drifts r;
  for (const StepDiagnostics& s : d) {
    r.volume = std::max(r.volume, std::abs(s.volume - d[0].volume) / d[0].volume);
    r.area = std::max(r.area, std::abs(s.area - d[0].area) / d[0].area);
    if (s.step > 0) r.osmotic_power = std::max(r.osmotic_power, std::abs(s.osmotic_power) / s.dissipation);
  }
  r.energy_residual = relative_energy_residual(d, judge_from);
  return r;
}

/// Runs `steps` steps of `settings` without and with volume_constraint: the volume is held to
/// 1e-10 relative (and changes without), the area changes and the energy residual r^n after
/// judge_from agree within 20 %.
inline void expect_volume_constraint_holds(SurfaceMeshData surface, SimulationSettings settings, int steps,
                             Real judge_from) {
  Drifts result[2];
  for (const bool constrained : {false, true}) {
    settings.model.volume_constraint = constrained;
    result[constrained] = volume_drifts(run_steps(surface, settings, steps), judge_from);
    std::printf("volume_constraint %d: max relative change of the volume %.2e, of the area "
                "%.3e; mean |r^n| / mean D^n %.4f; max |osmotic power| / D^n %.2e\n",
                constrained, result[constrained].volume, result[constrained].area,
                result[constrained].energy_residual, result[constrained].osmotic_power);
  }
  const Drifts& with = result[1];
  const Drifts& without = result[0];
  EXPECT_LT(with.volume, 1e-10);
  EXPECT_GT(without.volume, 1e-6);  // there is something to hold
  EXPECT_LT(std::abs(with.area - without.area), 0.2 * without.area);
  EXPECT_LT(std::abs(with.energy_residual - without.energy_residual),
            0.2 * without.energy_residual + 0.01);
}

/// The one-component model (phi constant, no line tension) with volume_constraint on the prolate
/// spheroid of reduced volume 0.9, level 2, Re 1, k 1, from rest: bending drives the shape
/// toward the Helfrich minimum at this area and volume, not toward the sphere.
struct ConstantPhiRelaxation {
  std::vector<StepDiagnostics> steps;  // element 0 the initial state
  Real axis_ratio0 = 0, axis_ratio = 0;
};

inline ConstantPhiRelaxation relax_at_constant_volume(Real tau, Real t_end) {
  SimulationSettings settings;
  settings.model.model = ReducedModel::one_component;
  settings.model.Re = 1.0;
  settings.model.k = {1.0, 1.0};
  settings.model.volume_constraint = true;
  settings.tau = tau;
  const SurfaceMeshData surface = spheroid(0.9, SpheroidShape::prolate, 2);
  ConstantPhiRelaxation r;
  r.axis_ratio0 = axis_ratio(surface.nodes);
  Simulation simulation(surface, settings);
  r.steps = run_steps(simulation, static_cast<int>(std::lround(t_end / tau)));
  r.axis_ratio = axis_ratio(simulation.surface().geometry().nodes());
  return r;
}

/// Sum of the increases of E_total over the steps (0 for an energy that never rises).
inline Real energy_increase(const std::vector<StepDiagnostics>& d) {
  Real rise = 0;
  for (std::size_t n = 1; n < d.size(); ++n) rise += std::max(0.0, d[n].E_total - d[n - 1].E_total);
  return rise;
}

// The energy-law runs: t in [0, 0.2], r^n judged over t in (0.1, 0.2], after the initial
// transient (D^n is tiny while the flow starts from rest, and the discrete profile adjusts).
inline constexpr Real kEndTime = 0.2;
inline constexpr Real kJudgeFrom = 0.1;

// The power of the GL normal force on the current surface, int b_N^GL . u, with
// b_N^GL = s~ [(eps/2 |grad phi|^2 + W/eps) H_h - eps grad phi . B_h grad phi] nu (MODEL.md 2).
// Without the force in the momentum equation the energy law reads dE/dt + D = -int b_N^GL . u.
inline Real gl_normal_power(const Simulation& simulation) {
  const SurfaceGeometry& geometry = simulation.surface().geometry();
  const SurfaceFields& f = simulation.fields();
  const ModelParameters& par = simulation.settings().model;
  const Index n = geometry.mesh().n_p2_nodes();
  Real power = 0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const auto& N = geometry.tables().p2_values[q];
      Real phi = 0, H = 0;
      Vec3 grad_phi = Vec3::Zero(), u = Vec3::Zero();
      for (int a = 0; a < 6; ++a) {
        phi += N[a] * f.phi[dofs[a]];
        H += N[a] * f.H[dofs[a]];
        grad_phi += f.phi[dofs[a]] * g.grad_p2.col(a);
        u += N[a] * node_vector(f.u, n, dofs[a]);
      }
      const Mat3& B = simulation.surface().shape_operator().at(t, q);
      const Real density = 0.5 * par.eps * grad_phi.squaredNorm() + double_well(phi) / par.eps;
      power += g.JxW * par.s_tilde() * (density * H - par.eps * grad_phi.dot(B * grad_phi)) *
               u.dot(g.nu);
    }
  }
  return power;
}

struct EnergyLawRun {
  Real relative_residual = 0;   // mean |r^n| / mean D^n over t in (kJudgeFrom, kEndTime]
  Real mean_residual = 0;       // mean r^n over the same steps
  Real mean_dissipation = 0;    // mean D^n
  Real mean_gl_power = 0;       // mean int b_N^GL . u^n
  Real final_kinetic = 0;
};

inline EnergyLawRun run_energy_law(int level, Real tau, bool gl_normal_force) {
  Simulation simulation(shifted_ellipsoid(level), coarse_settings(tau, gl_normal_force));
  std::vector<StepDiagnostics> d{simulation.initialize()};
  EnergyLawRun result;
  int judged = 0;
  const int steps = static_cast<int>(std::lround(kEndTime / tau));
  for (int n = 1; n <= steps; ++n) {
    d.push_back(simulation.step());
    if (d.back().t > kJudgeFrom + 1e-12) {
      result.mean_residual += d.back().energy_residual;
      result.mean_dissipation += d.back().dissipation;
      result.mean_gl_power += gl_normal_power(simulation);
      ++judged;
    }
  }
  result.mean_residual /= judged;
  result.mean_dissipation /= judged;
  result.mean_gl_power /= judged;
  result.relative_residual = relative_energy_residual(d, kJudgeFrom);
  result.final_kinetic = d.back().E_K;
  std::printf("level %d tau %.4f gl_normal_force %d: mean|r|/mean D = %.4f, mean r = %+.4e, "
              "mean D = %.4e, mean int b_N^GL.u = %+.4e, E_K(0.2) = %.4e\n",
              level, tau, gl_normal_force ? 1 : 0, result.relative_residual, result.mean_residual,
              result.mean_dissipation, result.mean_gl_power, result.final_kinetic);
  return result;
}

}  // namespace vesicle::testing
