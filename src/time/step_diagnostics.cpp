#include "time/step_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "common/error.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/energies.hpp"
#include "models/rigid_motion.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {

namespace {
// The one list of columns, in diagnostics.csv order: f(name, member) for every member.
template <typename Diagnostics, typename F>
void for_each_column(Diagnostics& d, F&& f) {
  f("step", d.step), f("t", d.t), f("tau", d.tau), f("E_K", d.E_K), f("E_GL", d.E_GL);
  f("E_H", d.E_H), f("E_total", d.E_total), f("dissipation", d.dissipation);
  f("energy_residual", d.energy_residual), f("E_rate_ch", d.E_rate_ch);
  f("E_rate_kinetic", d.E_rate_kinetic), f("E_rate_curvature", d.E_rate_curvature);
  f("E_rate_normal", d.E_rate_normal);
  f("E_rate_redistribution", d.E_rate_redistribution), f("max_redistribution", d.max_redistribution);
  f("E_H_rate_ch", d.E_H_rate_ch), f("E_H_rate_normal", d.E_H_rate_normal);
  f("E_H_rate_redistribution", d.E_H_rate_redistribution);
  f("area", d.area), f("volume", d.volume), f("reduced_volume", d.reduced_volume);
  f("phi_integral", d.phi_integral), f("div_u_l2", d.div_u_l2), f("u_normal_l2", d.u_normal_l2);
  f("momentum", d.momentum), f("angular_momentum", d.angular_momentum);
  f("constraint_force", d.constraint_force), f("constraint_torque", d.constraint_torque);
  f("constraint_power", d.constraint_power);
  f("osmotic_pressure", d.osmotic_pressure), f("osmotic_power", d.osmotic_power);
  f("K_min", d.K_min), f("K_max", d.K_max), f("K_min_B", d.K_min_B), f("K_max_B", d.K_max_B);
  f("H_min", d.H_min), f("H_max", d.H_max);
  f("trB_minus_H_l2", d.trB_minus_H_l2), f("H_int_phase_minus", d.H_int_phase_minus);
  f("H_int_phase_plus", d.H_int_phase_plus), f("H_mean_phase_minus", d.H_mean_phase_minus);
  f("H_mean_phase_plus", d.H_mean_phase_plus), f("E_H_phase_minus", d.E_H_phase_minus);
  f("E_H_phase_plus", d.E_H_phase_plus), f("min_angle", d.min_angle);
  f("triangles", d.triangles), f("flow_unknowns", d.flow_unknowns);
  f("adapt_energy_jump", d.adapt_energy_jump);
  f("ch_iterations", d.ch_iterations), f("flow_iterations", d.flow_iterations);
  f("ch_assembly_s", d.ch_assembly_s), f("ch_solve_s", d.ch_solve_s);
  f("flow_assembly_s", d.flow_assembly_s), f("flow_solve_s", d.flow_solve_s);
  f("geometry_s", d.geometry_s), f("measure_s", d.measure_s), f("step_s", d.step_s);
  f("adapt_s", d.adapt_s);
}
}  // namespace

std::vector<std::string> StepDiagnostics::columns() {
  std::vector<std::string> names;
  const StepDiagnostics d;
  for_each_column(d, [&](const char* name, const auto&) { names.emplace_back(name); });
  return names;
}

std::vector<double> StepDiagnostics::values() const {
  std::vector<double> v;
  for_each_column(*this, [&](const char*, const auto& value) {
    v.push_back(static_cast<double>(value));
  });
  return v;
}

StepDiagnostics StepDiagnostics::from_values(std::span<const double> values) {
  StepDiagnostics d;
  VESICLE_CHECK(values.size() == columns().size(), "diagnostics need " << columns().size()
                                                                       << " values, got "
                                                                       << values.size());
  std::size_t i = 0;
  for_each_column(d, [&](const char*, auto& value) {
    value = static_cast<std::remove_reference_t<decltype(value)>>(values[i++]);
  });
  return d;
}

void measure_state(const SurfaceGeometry& geometry, const ShapeOperatorField& B,
                   const SurfaceFields& fields, const ModelParameters& parameters,
                   StepDiagnostics& d) {
  const EnergyParts E = energy_parts(geometry, fields, parameters);
  d.E_K = E.E_K, d.E_GL = E.E_GL, d.E_H = E.E_H;
  const Momenta m = momenta(geometry, fields.u);
  d.momentum = m.linear.norm();
  d.angular_momentum = m.angular.norm();
  const PhaseSplit E_H_split = fields.H.size()
                                   ? helfrich_energy_by_phase(geometry, fields.phi, fields.H,
                                                              parameters)
                                   : PhaseSplit{};
  d.E_H_phase_minus = E_H_split.minus;
  d.E_H_phase_plus = E_H_split.plus;
  d.E_total = E.total();
  d.area = geometry.area();
  d.volume = geometry.volume();
  d.reduced_volume = vesicle::reduced_volume(d.volume, d.area);
  d.phi_integral = integral(geometry, fields.phi);
  d.K_min = d.K_min_B = std::numeric_limits<Real>::infinity();
  d.K_max = d.K_max_B = -d.K_min;
  Real trB_minus_H = 0, area_minus = 0, area_plus = 0;
  d.H_int_phase_minus = d.H_int_phase_plus = 0;
  const bool has_H = fields.H.size() > 0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Mat3& Bq = B.at(t, q);
      const Real trB = Bq.trace();
      const Real K_B = 0.5 * (trB * trB - Bq.squaredNorm());
      d.K_min_B = std::min(d.K_min_B, K_B);
      d.K_max_B = std::max(d.K_max_B, K_B);
      d.K_min = std::min(d.K_min, g.K);
      d.K_max = std::max(d.K_max, g.K);
      const auto& N = geometry.tables().p2_values[q];
      Real phi = 0, H = 0;
      for (int a = 0; a < 6; ++a) {
        phi += N[a] * fields.phi[dofs[a]];
        if (has_H) H += N[a] * fields.H[dofs[a]];
      }
      if (!has_H) H = trB;
      trB_minus_H += g.JxW * (trB - H) * (trB - H);
      if (phi < 0) {
        d.H_int_phase_minus += g.JxW * H;
        area_minus += g.JxW;
      } else if (phi > 0) {
        d.H_int_phase_plus += g.JxW * H;
        area_plus += g.JxW;
      }
    }
  }
  d.trB_minus_H_l2 = std::sqrt(trB_minus_H);
  d.H_mean_phase_minus = area_minus > 0 ? d.H_int_phase_minus / area_minus : 0.0;
  d.H_mean_phase_plus = area_plus > 0 ? d.H_int_phase_plus / area_plus : 0.0;
  if (has_H) {
    d.H_min = fields.H.minCoeff();
    d.H_max = fields.H.maxCoeff();
  } else {
    d.H_min = d.H_max = 0;
  }
  d.min_angle = mesh_quality(geometry.mesh(), geometry.nodes()).min_angle_degrees;
  d.triangles = geometry.mesh().n_triangles();
  d.flow_unknowns = SurfaceFlowStep::system_size(geometry.mesh(), parameters);
}

void measure_dissipation(const SurfaceGeometry& geometry, const SurfaceFields& fields,
                         const ModelParameters& parameters, StepDiagnostics& d) {
  const Index n = geometry.mesh().n_p2_nodes();
  Real sigma2 = 0, u2 = 0, div2 = 0, normal2 = 0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    const Eigen::Matrix<double, 6, 3> ue = element_vectors(fields.u, n, dofs);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Vec3 u = ue.transpose() * geometry.tables().p2_values[q];
      const Mat3 grad_C = ue.transpose() * g.grad_p2.transpose();  // row = component
      const Mat3 grad_P = g.P() * grad_C;
      const Mat3 sigma = 0.5 * (grad_P + grad_P.transpose());
      sigma2 += g.JxW * sigma.squaredNorm();
      u2 += g.JxW * u.squaredNorm();
      div2 += g.JxW * std::pow(grad_C.trace(), 2);
      normal2 += g.JxW * std::pow(u.dot(g.nu), 2);
    }
  }
  const Real grad_mu =
      parameters.has_phase_field() ? l2_norm_gradient(geometry, fields.mu) : 0.0;
  const Real viscous = parameters.has_inertia() ? 2.0 / parameters.Re * sigma2 : 0.0;
  d.dissipation = viscous + parameters.friction() * u2 + parameters.m * grad_mu * grad_mu;
  d.div_u_l2 = std::sqrt(div2);
  d.u_normal_l2 = std::sqrt(normal2);
}

}  // namespace vesicle
