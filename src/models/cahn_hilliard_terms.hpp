#pragma once
// The terms of the Cahn-Hilliard step (MODEL.md 3.2, its first equation times tau) as element
// kernels at one quadrature point, adding to the element matrix L and vector r of the layout
// {phi: P2, mu: P2}; phi and mu are the first rows of the two fields in the element numbering
// (BlockLayout::element_offset). Rows are test functions (psi for phi's rows, xi for mu's),
// columns unknowns, and every term is written as "left side = r".
#include "assembly/basis_at_point.hpp"
#include "assembly/system_matrix.hpp"

namespace vesicle {

/// Time derivative and transport, times tau: (phi, psi) + tau (w . grad phi, psi) on (phi, phi)
/// and (phi^{n-1}, psi) in r; w is the lagged relative velocity.
void add_phase_transport(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int phi,
                         Real tau, const Vec3& w, Real phi_old);

/// Diffusion of the chemical potential, times tau: tau m (grad mu, grad psi) on (phi, mu).
void add_mobility(ElementMatrix& L, const BasisAtPoint& x, int phi, int mu, Real tau_m);

/// The chemical potential itself: (mu, xi) on (mu, mu).
void add_chemical_potential(ElementMatrix& L, const BasisAtPoint& x, int mu);

/// Ginzburg-Landau part of mu with the double well linearized about phi^{n-1}:
/// -s eps (grad phi, grad xi) - (s/eps) ((3 phi_old^2 - 1) phi, xi) on (mu, phi) and
/// (s/eps) (-2 phi_old^3, xi) in r (s = s~).
void add_ginzburg_landau(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int mu,
                         int phi, Real s, Real eps, Real phi_old);

/// Bending part of mu, explicit in (phi^{n-1}, H^{n-1}):
/// (k'/2 (H - H0)^2 - k H0' (H - H0), xi) in r, with k, k', H0, H0' at phi^{n-1}.
void add_bending_potential(ElementVector& r, const BasisAtPoint& x, int mu, Real k, Real dk,
                           Real H0, Real dH0, Real H_old);

}  // namespace vesicle
