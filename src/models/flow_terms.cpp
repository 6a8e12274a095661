#include "models/flow_terms.hpp"

#include "models/material_functions.hpp"

namespace vesicle {

Eigen::Matrix<double, 3, 18> normal_component_gradients(const BasisAtPoint& x) {
  Eigen::Matrix<double, 3, 18> grad_vn;
  for (int i = 0; i < 3; ++i) {
    for (int a = 0; a < 6; ++a) {
      grad_vn.col(6 * i + a) = x.g.nu[i] * x.G.col(a) - x.N[a] * x.g.B.col(i);
    }
  }
  return grad_vn;
}

void add_material_derivative(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int u,
                             Real tau, const Vec3& w, const Vec3& u_old) {
  // time derivative and the advection grad_w u (componentwise): the same for all i
  const Vec6 NJ = x.JxW * x.N;
  const Mat66 uu = (1.0 / tau) * x.NN + NJ * (x.G.transpose() * w).transpose();
  for (int i = 0; i < 3; ++i) {
    L.block<6, 6>(u + 6 * i, u + 6 * i) += uu;
    for (int a = 0; a < 6; ++a) r[u + 6 * i + a] += x.JxW * x.N[a] * u_old[i] / tau;
  }
}

void add_friction(ElementMatrix& L, const BasisAtPoint& x, int u, Real gamma) {
  for (int i = 0; i < 3; ++i) L.block<6, 6>(u + 6 * i, u + 6 * i) += gamma * x.NN;
}

void add_viscous(ElementMatrix& L, const BasisAtPoint& x, int u, Real Re) {
  // (2/Re)(sigma(u), grad_P v) = (1/Re)[P_ij grad phi_a . grad phi_b + d_j phi_a d_i phi_b]
  // for v = phi_a e_i, u = phi_b e_j.
  const Real inv_Re = 1.0 / Re;
  const Mat3 P = x.g.P();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      L.block<6, 6>(u + 6 * i, u + 6 * j) +=
          (P(i, j) * inv_Re) * x.GG + (x.JxW * inv_Re) * x.G.row(j).transpose() * x.G.row(i);
    }
  }
}

void add_pressure(ElementMatrix& L, const BasisAtPoint& x, int u, int p) {
  // div_P(phi_a e_i) = d_i phi_a
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix<double, 6, 3> d = -x.JxW * x.G.row(i).transpose() * x.N1.transpose();
    L.block<6, 3>(u + 6 * i, p) += d;
    L.block<3, 6>(p, u + 6 * i) += d.transpose();
  }
}

void add_phase_field_force(ElementVector& r, const BasisAtPoint& x, int u, Real mu,
                           const Vec3& grad_phi) {
  for (int i = 0; i < 3; ++i) {
    for (int a = 0; a < 6; ++a) r[u + 6 * i + a] += x.JxW * mu * grad_phi[i] * x.N[a];
  }
}

void add_phase_field_force_coupling(ElementMatrix& L, const BasisAtPoint& x, int u, int mu,
                                    const Vec3& grad_phi) {
  for (int i = 0; i < 3; ++i) L.block<6, 6>(u + 6 * i, mu) -= grad_phi[i] * x.NN;
}

void add_transport_coupling(ElementMatrix& L, const BasisAtPoint& x, int phi, int u, int Y,
                            Real tau, const Vec3& grad_phi) {
  for (int i = 0; i < 3; ++i) {
    L.block<6, 6>(phi, u + 6 * i) += (tau * grad_phi[i]) * x.NN;
    L.block<6, 6>(phi, Y + 6 * i) -= grad_phi[i] * x.NN;
  }
}

void add_bending(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int u, int H,
                 const PhaseAtPoint& phase, const Mat3& B) {
  const Real trB = B.trace();
  const Real beta = B.squaredNorm() - 0.5 * trB * (trB - phase.H0);
  const Eigen::Matrix<double, 3, 18> grad_vn = normal_component_gradients(x);
  // grad(k phi_b) = k grad phi_b + phi_b k' grad phi (column b)
  const Mat36 grad_kH = phase.k * x.G + (phase.dk * phase.grad_phi) * x.N.transpose();
  Eigen::Matrix<double, 18, 1> nu_N;  // v.nu of v = phi_a e_i, row 6 i + a
  for (int i = 0; i < 3; ++i) nu_N.segment<6>(6 * i) = x.g.nu[i] * x.N;
  L.block<18, 6>(u, H) +=
      x.JxW * ((phase.k * beta) * nu_N * x.N.transpose() - grad_vn.transpose() * grad_kH);
  // f0 = -k H0, grad f0 = -(H0 k' + k H0') grad phi
  const Real f0 = -phase.k * phase.H0;
  const Vec3 grad_f0 = -(phase.H0 * phase.dk + phase.k * phase.dH0) * phase.grad_phi;
  for (int row = 0; row < 18; ++row) {
    r[u + row] += x.JxW * (grad_f0.dot(grad_vn.col(row)) - f0 * beta * nu_N[row]);
  }
}

void add_gl_normal_force(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int u, int H,
                         Real s, Real eps, const PhaseAtPoint& phase, const Mat3& B) {
  const Real g_gl = 0.5 * eps * phase.grad_phi.squaredNorm() + double_well(phase.phi) / eps;
  const Real normal_density = -s * eps * phase.grad_phi.dot(B * phase.grad_phi);
  for (int i = 0; i < 3; ++i) {
    L.block<6, 6>(u + 6 * i, H) -= (s * g_gl * x.g.nu[i]) * x.NN;
    for (int a = 0; a < 6; ++a) {
      r[u + 6 * i + a] += x.JxW * normal_density * x.N[a] * x.g.nu[i];
    }
  }
}

void add_normal_velocity(ElementMatrix& L, const BasisAtPoint& x, int H, int u, Real tau) {
  for (int i = 0; i < 3; ++i) L.block<6, 6>(H, u + 6 * i) -= (tau * x.g.nu[i]) * x.NN;
}

void add_mesh_redistribution(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int H,
                             int Y) {
  for (int i = 0; i < 3; ++i) {
    L.block<6, 6>(H, Y + 6 * i) += x.g.nu[i] * x.NN;
    L.block<6, 6>(Y + 6 * i, H) += x.g.nu[i] * x.NN;
    L.block<6, 6>(Y + 6 * i, Y + 6 * i) += x.GG;
    // (grad_C X, grad_C Z) = (P, e_i grad phi_a^T) = (grad_S phi_a)_i
    r.segment<6>(Y + 6 * i) -= x.JxW * x.G.row(i).transpose();
  }
}

void add_normal_multiplier(ElementMatrix& L, const BasisAtPoint& x, int u, int lambda) {
  for (int i = 0; i < 3; ++i) {
    L.block<6, 6>(u + 6 * i, lambda) += x.g.nu[i] * x.NN;
    L.block<6, 6>(lambda, u + 6 * i) += x.g.nu[i] * x.NN;  // NN is symmetric
  }
}

}  // namespace vesicle
