#pragma once
// The non-dimensional parameters of MODEL.md 2 and the scheme switches of MODEL.md 3.3.
#include <cmath>

#include "models/material_functions.hpp"

namespace vesicle {

/// How the shape operator B_h entering beta, the GL normal force and K is computed (MODEL.md 3.3).
enum class ShapeOperatorMethod {
  p2_map,           ///< from the second derivatives of the P2 map, per quadrature point
  projected_normal  ///< B_h = -P grad(Pi_h nu_h), Pi_h the L2 projection onto (P2)^3
};

/// What the tangential node motion of the mesh equation aims at (MODEL.md 3.3).
enum class MeshRedistribution {
  balance,     ///< BGN balance of the new nodes on S^{n-1}, every step (the paper's scheme)
  incremental  ///< the balance up to the tangential defect of the previous step (rest stays rest)
};

/// Which equations are solved (MODEL.md 6).
enum class ReducedModel {
  full,                  ///< two-phase fluid deformable surface
  one_component,         ///< fluid deformable surface, phi constant, no Cahn-Hilliard step
  stationary_two_phase,  ///< surface Navier-Stokes-Cahn-Hilliard on a fixed surface (u.nu = 0)
  stationary_one_phase,  ///< surface Navier-Stokes on a fixed surface (u.nu = 0)
  /// the overdamped limit gamma -> infinity of the full model (paper appendix): the phase field
  /// on a moving surface with u = -grad_S p - p H nu + b_T + b_N, div_P u = 0 (no inertia, no
  /// viscosity, friction 1); sigma, k, m are the rescaled sigma~, k~, m~ of the paper
  overdamped
};

/// What the overdamped limit keeps of the surface area (paper appendix).
enum class AreaConstraint {
  local,  ///< local inextensibility div_P u = 0, with the surface pressure p (the paper's model)
  global  ///< the total area only, by one multiplier p (Wang-Du, Elliott-Stinner): u_T = mu grad phi
};

struct ModelParameters {
  Real eps = 0.02;    ///< interface width
  Real m = 1e-3;      ///< mobility
  Real sigma = 1.0;   ///< line tension
  Real Re = 3.0;      ///< Reynolds number
  Real gamma = 0.0;   ///< friction
  PhaseInterpolation k{0.02, 0.02};  ///< bending stiffness k(phi) (k1 at phi = +1)
  PhaseInterpolation H0{0.0, 0.0};   ///< spontaneous curvature H0(phi)
  bool gl_normal_force = true;       ///< include the Ginzburg-Landau normal force (MODEL.md 3.3 b)
  /// On a moving surface, let the momentum and angular momentum change only by friction, as in
  /// the continuous model (the discrete forces have a net force and torque of discretization size).
  bool conserve_momentum = true;
  /// On a moving surface, hold the enclosed volume at its initial value by a Lagrange multiplier
  /// (an osmotic pressure); false = the paper's model, which keeps only the area.
  bool volume_constraint = false;
  /// Default from the energy law: with the projected normal the spatial part of the residual r^n
  /// is about zero on levels 2-3, with the P2 map's B it is 0.013 and 0.007 (docs/validation.md).
  ShapeOperatorMethod shape_operator = ShapeOperatorMethod::projected_normal;
  MeshRedistribution redistribution = MeshRedistribution::balance;
  ReducedModel model = ReducedModel::full;
  AreaConstraint area_constraint = AreaConstraint::local;  ///< overdamped limit only

  /// Rescaled line tension s~ = 3 / (2 sqrt 2) sigma: the 1D tanh profile of W carries
  /// energy 2 sqrt 2 / 3 per unit length (MODEL.md 2; the paper's "3/2 sqrt 2" is a typo).
  Real s_tilde() const { return 3.0 / (2.0 * std::sqrt(2.0)) * sigma; }
  bool has_phase_field() const {
    return model == ReducedModel::full || model == ReducedModel::stationary_two_phase ||
           model == ReducedModel::overdamped;
  }
  bool surface_moves() const {
    return model == ReducedModel::full || model == ReducedModel::one_component ||
           model == ReducedModel::overdamped;
  }
  /// The material derivative of u and the viscous stress are in the momentum equation, and the
  /// kinetic energy E_K in the total energy: every model but the overdamped limit.
  bool has_inertia() const { return model != ReducedModel::overdamped; }
  /// The friction coefficient of the momentum equation: gamma, and 1 in the overdamped limit
  /// (time is rescaled by the friction there, paper appendix).
  Real friction() const { return has_inertia() ? gamma : 1.0; }
};

}  // namespace vesicle
