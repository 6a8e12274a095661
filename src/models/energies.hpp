#pragma once
// The energies of MODEL.md 2 and the integrals the diagnostics need, on the curved P2 surface,
// by the geometry's quadrature rule (the same rule the steps assemble with, so the discrete
// energy laws hold at the level of the quadrature). Fields are nodal P2 vectors: scalar fields
// one value per P2 node, vector fields component-blocked (surface_fields.hpp). Sums are
// deterministic: per-element values are computed in parallel and added in element order.
#include "geometry/surface_geometry.hpp"
#include "models/model_parameters.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

// E_GL, E_H, E_K and total_energy work in either GeometryCache mode; the other integrals need
// GeometryCache::full.

/// E_GL = int s~ (eps/2 |grad_S phi|^2 + W(phi)/eps), W(phi) = (phi^2 - 1)^2 / 4.
Real ginzburg_landau_energy(const SurfaceGeometry& geometry, const VecX& phi,
                            const ModelParameters& parameters);

/// E_H = int k(phi)/2 (H - H0(phi))^2, with H the P2 mean curvature unknown (not tr B_h).
Real helfrich_energy(const SurfaceGeometry& geometry, const VecX& phi, const VecX& H,
                     const ModelParameters& parameters);

/// E_H split by the phase at the quadrature point: `minus` over phi < 0, `plus` over phi >= 0
/// (their sum is helfrich_energy up to the order of summation).
struct PhaseSplit {
  Real minus = 0, plus = 0;
};
PhaseSplit helfrich_energy_by_phase(const SurfaceGeometry& geometry, const VecX& phi,
                                    const VecX& H, const ModelParameters& parameters);

/// E_K = int |u|^2 / 2, u a component-blocked (P2)^3 field.
Real kinetic_energy(const SurfaceGeometry& geometry, const VecX& u);

/// The kinetic energy of the model: E_K, and 0 without inertia (the overdamped limit, where u
/// is a rate of the energy's descent, not a state).
Real kinetic_energy(const SurfaceGeometry& geometry, const VecX& u,
                    const ModelParameters& parameters);

/// The parts of the energy of the fields on this surface, as measured in the diagnostics: E_K
/// only with inertia, E_GL only with a phase field, E_H only with a mean curvature unknown
/// (fields.H not empty); the others 0.
struct EnergyParts {
  Real E_K = 0, E_GL = 0, E_H = 0;
  Real total() const { return E_K + E_GL + E_H; }
};
EnergyParts energy_parts(const SurfaceGeometry& geometry, const SurfaceFields& fields,
                         const ModelParameters& parameters);
/// E_K + E_GL + E_H: energy_parts(...).total().
Real total_energy(const SurfaceGeometry& geometry, const SurfaceFields& fields,
                  const ModelParameters& parameters);

/// int f for a scalar P2 field f.
Real integral(const SurfaceGeometry& geometry, const VecX& f);

/// ||grad_S f||_{L2} = sqrt(int |grad_S f|^2) for a scalar P2 field f.
Real l2_norm_gradient(const SurfaceGeometry& geometry, const VecX& f);

/// ||f||_{L2} = sqrt(int f^2) for a scalar P2 field f.
Real l2_norm(const SurfaceGeometry& geometry, const VecX& f);

}  // namespace vesicle
