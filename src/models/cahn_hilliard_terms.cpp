#include "models/cahn_hilliard_terms.hpp"

namespace vesicle {

void add_phase_transport(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int phi,
                         Real tau, const Vec3& w, Real phi_old) {
  const Vec6 w_grad = x.G.transpose() * w;  // w . grad phi_b
  L.block<6, 6>(phi, phi) += x.NN + (tau * x.JxW * x.N) * w_grad.transpose();
  r.segment<6>(phi) += (x.JxW * phi_old) * x.N;
}

void add_mobility(ElementMatrix& L, const BasisAtPoint& x, int phi, int mu, Real tau_m) {
  L.block<6, 6>(phi, mu) += tau_m * x.GG;
}

void add_chemical_potential(ElementMatrix& L, const BasisAtPoint& x, int mu) {
  L.block<6, 6>(mu, mu) += x.NN;
}

void add_ginzburg_landau(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int mu,
                         int phi, Real s, Real eps, Real phi_old) {
  // W'(phi) ~ -2 phi_old^3 + (3 phi_old^2 - 1) phi
  const Real reaction = (s / eps) * (3.0 * phi_old * phi_old - 1.0);
  L.block<6, 6>(mu, phi) -= (s * eps) * x.GG + reaction * x.NN;
  r.segment<6>(mu) += (x.JxW * (s / eps) * (-2.0 * phi_old * phi_old * phi_old)) * x.N;
}

void add_bending_potential(ElementVector& r, const BasisAtPoint& x, int mu, Real k, Real dk,
                           Real H0, Real dH0, Real H_old) {
  const Real dH = H_old - H0;
  r.segment<6>(mu) += (x.JxW * (0.5 * dk * dH * dH - k * dH0 * dH)) * x.N;
}

}  // namespace vesicle
