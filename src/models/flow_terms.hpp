#pragma once
// The terms of the flow step (MODEL.md 3.3) as element kernels at one quadrature point: each
// adds its part of the weak form, times the point's weight, to the element matrix L and the
// element vector r of the system's BlockLayout (SurfaceFlowStep assembles them all; the mesh
// pre-relaxation only the mesh redistribution). Fields are given by their first row in the
// element numbering (BlockLayout::element_offset): the P2 fields u and Y take 6 rows per
// component (component i of u at rows u + 6 i .. u + 6 i + 5), H (or lambda) 6 and p 3.
// Rows are test functions, columns unknowns; every term is written as "left side = r", so a
// term moved to the left changes sign.
#include "assembly/basis_at_point.hpp"
#include "assembly/system_matrix.hpp"

namespace vesicle {

/// phi^n at a point and the material functions of MODEL.md 2 there.
struct PhaseAtPoint {
  Real phi = 0;
  Vec3 grad_phi = Vec3::Zero();  ///< grad_S phi^n
  Real k = 0, dk = 0;            ///< k(phi), k'(phi)
  Real H0 = 0, dH0 = 0;          ///< H0(phi), H0'(phi)
};

/// grad_S (v . nu) = nu_i grad_S phi_a - phi_a B e_i for the test functions v = phi_a e_i
/// (column 6 i + a), with the shape operator B of the P2 map (MODEL.md 1).
Eigen::Matrix<double, 3, 18> normal_component_gradients(const BasisAtPoint& x);

/// Material derivative: (u/tau + grad_w u, v) on (u, u), one scalar block per component, and
/// (u^{n-1}/tau, v) in r; w is the lagged relative velocity.
void add_material_derivative(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int u,
                             Real tau, const Vec3& w, const Vec3& u_old);

/// Friction: gamma (u, v) on (u, u), one scalar block per component (in the overdamped limit,
/// gamma = 1, all that is left of the momentum equation's left side).
void add_friction(ElementMatrix& L, const BasisAtPoint& x, int u, Real gamma);

/// Viscous stress: (2/Re) (sigma(u), grad_P v) on (u, u). Rigid motions (translations and
/// rotations x -> omega x X of the discrete surface) are its null space.
void add_viscous(ElementMatrix& L, const BasisAtPoint& x, int u, Real Re);

/// Pressure and inextensibility: -(p, div_P v) on (u, p) and -(div_P u, q) on (p, u)
/// (the continuity row times -1 keeps the system's (u, p) part symmetric).
void add_pressure(ElementMatrix& L, const BasisAtPoint& x, int u, int p);

/// Tangential phase-field force b_T: (mu^n grad phi^n, v) in r.
void add_phase_field_force(ElementVector& r, const BasisAtPoint& x, int u, Real mu,
                           const Vec3& grad_phi);

/// Tangential phase-field force b_T with mu the unknown (the overdamped limit's coupled step):
/// -(mu grad phi, v) on (u, mu), grad phi = grad_S phi^{n-1}.
void add_phase_field_force_coupling(ElementMatrix& L, const BasisAtPoint& x, int u, int mu,
                                    const Vec3& grad_phi);

/// Transport of phi by the relative velocity w = u^n - Y^n/tau in the Cahn-Hilliard rows (times
/// tau, as add_phase_transport) of the overdamped limit's coupled step: tau (u . grad phi, psi) on
/// (phi, u) and -(Y . grad phi, psi) on (phi, Y), grad phi = grad_S phi^{n-1}. With
/// add_phase_field_force_coupling, tested by mu^n and u^n, the two powers cancel exactly.
void add_transport_coupling(ElementMatrix& L, const BasisAtPoint& x, int phi, int u, int Y,
                            Real tau, const Vec3& grad_phi);

/// Helfrich part of b_N with f = k (H - H0) = k H + f0, f0 = -k H0: the implicit part
/// -(grad(k H), grad(v.nu)) + (k H beta, v.nu) on (u, H), and
/// (grad f0, grad(v.nu)) - (f0 beta, v.nu) in r, with beta = |B|^2 - tr B (tr B - H0) / 2 of
/// the shape operator B (B_h of S^{n-1}).
void add_bending(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int u, int H,
                 const PhaseAtPoint& phase, const Mat3& B);

/// Ginzburg-Landau part of b_N: -(s (eps/2 |grad phi|^2 + W(phi)/eps) H, v.nu) on (u, H) and
/// -(s eps grad phi . B grad phi, v.nu) in r (s = s~, B = B_h).
void add_gl_normal_force(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int u, int H,
                         Real s, Real eps, const PhaseAtPoint& phase, const Mat3& B);

/// Normal motion of the surface, the kinematic row times tau: -tau (u.nu, s) on (H, u) (the
/// rows of the test functions s share H's numbering; (Y.nu, s) is in add_mesh_redistribution).
void add_normal_velocity(ElementMatrix& L, const BasisAtPoint& x, int H, int u, Real tau);

/// Mesh redistribution of Barrett, Garcke and Nuernberg: (Y.nu, s) on (H, Y),
/// (H nu, Z) on (Y, H) and (grad_C Y, grad_C Z) on (Y, Y), and -(grad_C X, grad_C Z) in r,
/// where grad_C X = P exactly on the discrete surface.
void add_mesh_redistribution(ElementMatrix& L, ElementVector& r, const BasisAtPoint& x, int H,
                             int Y);

/// Stationary surface: the multiplier lambda of u.nu = 0, (lambda, v.nu) on (u, lambda) and
/// (u.nu, s) on (lambda, u).
void add_normal_multiplier(ElementMatrix& L, const BasisAtPoint& x, int u, int lambda);

}  // namespace vesicle
