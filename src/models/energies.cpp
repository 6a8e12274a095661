#include "models/energies.hpp"

#include <cmath>
#include <utility>

#include "common/error.hpp"
#include "geometry/element_sum.hpp"
#include "models/material_functions.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

namespace {

void check_scalar(const SurfaceGeometry& geometry, const VecX& f, const char* what) {
  VESICLE_CHECK(f.size() == geometry.mesh().n_p2_nodes(),
                what << ": expected a P2 field of " << geometry.mesh().n_p2_nodes()
                     << " values, got " << f.size());
}

// The first-order geometry of element t at the quadrature points: read from the cache, or, with
// GeometryCache::none, computed now (a surface that is only measured, such as the intermediate
// surface of the energy split in time/simulation.cpp).
class ElementPoints {
 public:
  ElementPoints(const SurfaceGeometry& geometry, Index t)
      : geometry_(geometry), t_(t), cached_(geometry.cache() == GeometryCache::full) {
    if (!cached_) X_ = geometry.element_nodes(t);
  }
  Real JxW(Index q) const {
    return cached_ ? geometry_.at(t_, q).JxW : geometry_.surface_point(X_, q).JxW;
  }
  /// JxW and the surface gradients of the P2 shape functions at point q.
  std::pair<Real, Eigen::Matrix<double, 3, 6>> JxW_and_grad_p2(Index q) const {
    if (cached_) return {geometry_.at(t_, q).JxW, geometry_.at(t_, q).grad_p2};
    const SurfacePoint p = geometry_.surface_point(X_, q);
    return {p.JxW, surface_gradients<6>(p, geometry_.tables().p2_gradients[q].transpose())};
  }

 private:
  const SurfaceGeometry& geometry_;
  Index t_;
  bool cached_;
  ElementNodes X_;
};

}  // namespace

Real ginzburg_landau_energy(const SurfaceGeometry& geometry, const VecX& phi,
                            const ModelParameters& parameters) {
  check_scalar(geometry, phi, "ginzburg_landau_energy");
  const Real s = parameters.s_tilde();
  const Real eps = parameters.eps;
  return sum_over_elements(geometry, [&](Index t) {
    const auto phi_e = element_values(phi, geometry.mesh().p2_nodes(t));
    const ElementPoints points(geometry, t);
    Real sum = 0.0;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const auto [JxW, grad_p2] = points.JxW_and_grad_p2(q);
      const Real value = geometry.tables().p2_values[q].dot(phi_e);
      const Vec3 grad = grad_p2 * phi_e;
      sum += JxW * s * (0.5 * eps * grad.squaredNorm() + double_well(value) / eps);
    }
    return sum;
  });
}

namespace {
// sum_over_elements of the Helfrich density k(phi)/2 (H - H0(phi))^2 JxW at the quadrature
// points, each added to the slot that slot(phi_q) names (0 or 1).
template <typename Slot>
Eigen::Vector2d helfrich_sums(const SurfaceGeometry& geometry, const VecX& phi, const VecX& H,
                              const ModelParameters& parameters, Slot&& slot) {
  check_scalar(geometry, phi, "helfrich_energy (phi)");
  check_scalar(geometry, H, "helfrich_energy (H)");
  return sum_over_elements(geometry, [&](Index t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    const auto phi_e = element_values(phi, dofs);
    const auto H_e = element_values(H, dofs);
    const ElementPoints points(geometry, t);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const auto& N = geometry.tables().p2_values[q];
      const Real phi_q = N.dot(phi_e);
      const Real dH = N.dot(H_e) - parameters.H0.value(phi_q);
      sum[slot(phi_q)] += points.JxW(q) * 0.5 * parameters.k.value(phi_q) * dH * dH;
    }
    return sum;
  });
}
}  // namespace

Real helfrich_energy(const SurfaceGeometry& geometry, const VecX& phi, const VecX& H,
                     const ModelParameters& parameters) {
  return helfrich_sums(geometry, phi, H, parameters, [](Real) { return 0; })[0];
}

PhaseSplit helfrich_energy_by_phase(const SurfaceGeometry& geometry, const VecX& phi,
                                    const VecX& H, const ModelParameters& parameters) {
  const Eigen::Vector2d sums =
      helfrich_sums(geometry, phi, H, parameters, [](Real phi_q) { return phi_q < 0 ? 0 : 1; });
  return {sums[0], sums[1]};
}

Real kinetic_energy(const SurfaceGeometry& geometry, const VecX& u) {
  const Index n = geometry.mesh().n_p2_nodes();
  VESICLE_CHECK(u.size() == 3 * n, "kinetic_energy: expected a blocked (P2)^3 field of "
                                       << 3 * n << " values, got " << u.size());
  return sum_over_elements(geometry, [&](Index t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    Eigen::Matrix<double, 6, 3> u_e;
    for (int a = 0; a < 6; ++a) {
      for (int c = 0; c < 3; ++c) u_e(a, c) = u[c * n + dofs[a]];
    }
    const ElementPoints points(geometry, t);
    Real sum = 0.0;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const Vec3 uq = u_e.transpose() * geometry.tables().p2_values[q];
      sum += points.JxW(q) * 0.5 * uq.squaredNorm();
    }
    return sum;
  });
}

Real kinetic_energy(const SurfaceGeometry& geometry, const VecX& u,
                    const ModelParameters& parameters) {
  return parameters.has_inertia() ? kinetic_energy(geometry, u) : 0.0;
}

EnergyParts energy_parts(const SurfaceGeometry& geometry, const SurfaceFields& fields,
                         const ModelParameters& parameters) {
  EnergyParts e;
  e.E_K = kinetic_energy(geometry, fields.u, parameters);
  if (parameters.has_phase_field()) e.E_GL = ginzburg_landau_energy(geometry, fields.phi, parameters);
  if (fields.H.size()) e.E_H = helfrich_energy(geometry, fields.phi, fields.H, parameters);
  return e;
}

Real total_energy(const SurfaceGeometry& geometry, const SurfaceFields& fields,
                  const ModelParameters& parameters) {
  return energy_parts(geometry, fields, parameters).total();
}

Real integral(const SurfaceGeometry& geometry, const VecX& f) {
  check_scalar(geometry, f, "integral");
  return sum_over_elements(geometry, [&](Index t) {
    const auto f_e = element_values(f, geometry.mesh().p2_nodes(t));
    Real sum = 0.0;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      sum += geometry.at(t, q).JxW * geometry.tables().p2_values[q].dot(f_e);
    }
    return sum;
  });
}

Real l2_norm_gradient(const SurfaceGeometry& geometry, const VecX& f) {
  check_scalar(geometry, f, "l2_norm_gradient");
  return std::sqrt(sum_over_elements(geometry, [&](Index t) {
    const auto f_e = element_values(f, geometry.mesh().p2_nodes(t));
    Real sum = 0.0;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      sum += g.JxW * (g.grad_p2 * f_e).squaredNorm();
    }
    return sum;
  }));
}

Real l2_norm(const SurfaceGeometry& geometry, const VecX& f) {
  check_scalar(geometry, f, "l2_norm");
  return std::sqrt(sum_over_elements(geometry, [&](Index t) {
    const auto f_e = element_values(f, geometry.mesh().p2_nodes(t));
    Real sum = 0.0;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const Real v = geometry.tables().p2_values[q].dot(f_e);
      sum += geometry.at(t, q).JxW * v * v;
    }
    return sum;
  }));
}

}  // namespace vesicle
