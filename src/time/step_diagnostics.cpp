#include "time/step_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mesh/mesh_quality.hpp"
#include "models/energies.hpp"

namespace vesicle {

std::vector<std::string> StepDiagnostics::columns() {
  return {"step", "t", "tau", "E_K", "E_GL", "E_H", "E_total", "dissipation", "energy_residual",
          "area", "volume", "phi_integral", "div_u_l2", "u_normal_l2", "K_min", "K_max", "H_min",
          "H_max", "trB_minus_H_l2", "H_int_phase_minus", "H_int_phase_plus",
          "H_mean_phase_minus", "H_mean_phase_plus", "min_angle", "ch_iterations",
          "flow_iterations", "ch_assembly_s", "ch_solve_s", "flow_assembly_s", "flow_solve_s",
          "geometry_s", "measure_s", "step_s"};
}

std::vector<double> StepDiagnostics::values() const {
  return {static_cast<double>(step), t, tau, E_K, E_GL, E_H, E_total, dissipation,
          energy_residual, area, volume, phi_integral, div_u_l2, u_normal_l2, K_min, K_max,
          H_min, H_max, trB_minus_H_l2, H_int_phase_minus, H_int_phase_plus, H_mean_phase_minus,
          H_mean_phase_plus, min_angle, static_cast<double>(ch_iterations),
          static_cast<double>(flow_iterations), ch_assembly_s, ch_solve_s, flow_assembly_s,
          flow_solve_s, geometry_s, measure_s, step_s};
}

void measure_state(const SurfaceGeometry& geometry, const ShapeOperatorField& B,
                   const SurfaceFields& fields, const ModelParameters& parameters,
                   StepDiagnostics& d) {
  d.E_K = kinetic_energy(geometry, fields.u);
  d.E_GL = parameters.has_phase_field() ? ginzburg_landau_energy(geometry, fields.phi, parameters)
                                        : 0.0;
  d.E_H = fields.H.size() ? helfrich_energy(geometry, fields.phi, fields.H, parameters) : 0.0;
  d.E_total = d.E_K + d.E_GL + d.E_H;
  d.area = geometry.area();
  d.volume = geometry.volume();
  d.phi_integral = integral(geometry, fields.phi);
  d.K_min = std::numeric_limits<Real>::infinity();
  d.K_max = -d.K_min;
  Real trB_minus_H = 0, area_minus = 0, area_plus = 0;
  d.H_int_phase_minus = d.H_int_phase_plus = 0;
  const bool has_H = fields.H.size() > 0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Mat3& Bq = B.at(t, q);
      const Real trB = Bq.trace();
      const Real K = 0.5 * (trB * trB - Bq.squaredNorm());
      d.K_min = std::min(d.K_min, K);
      d.K_max = std::max(d.K_max, K);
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
  d.dissipation = 2.0 / parameters.Re * sigma2 + parameters.gamma * u2 +
                  parameters.m * grad_mu * grad_mu;
  d.div_u_l2 = std::sqrt(div2);
  d.u_normal_l2 = std::sqrt(normal2);
}

}  // namespace vesicle
