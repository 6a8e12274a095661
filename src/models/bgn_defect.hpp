#pragma once
// The defect of the discrete curvature identity of Barrett, Garcke and Nuernberg (MODEL.md 3.3):
//   R(Z) = (H nu_h, Z) + (grad_C X, grad_C Z)   for Z in (P2)^3 on S_h,
// which vanishes for every Z when the nodes X are in BGN balance with the curvature H. For P2 it
// does not vanish at rest (the relaxation contracts by about 0.998 per solve on level 3,
// docs/results/equilibrium.md), and its tangential part is what moves the nodes of a vesicle at
// rest: the incremental redistribution keeps that part from one step to the next.
#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// R(phi_j e_i) for every P2 node j and direction i: one row per node. H: a P2 field on the
/// surface's mesh. Needs GeometryCache::full.
Points bgn_defect(const SurfaceGeometry& geometry, const VecX& H);

/// The rows of R with their components along the nodal normals n_j removed: R_j - (R_j . n_j) n_j.
Points tangential_part(const Points& R, const Points& nodal_normals);

}  // namespace vesicle
