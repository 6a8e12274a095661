#pragma once
// The basic scalar surface forms on the curved P2 surface (mass, Laplace-Beltrami, loads),
// assembled into a fixed-pattern SystemMatrix. Element loops compute the first-order geometry
// per element (SurfaceGeometry::surface_point) and use the shape function tables of the
// reference element, so they work with either GeometryCache mode.
#include <functional>

#include "assembly/element_coloring.hpp"
#include "assembly/system_matrix.hpp"
#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// Scalar function of the geometry at a quadrature point (position, normal, ...).
using PointFunction = std::function<Real(const SurfacePoint&)>;

/// Load vector (f, phi_i) over the whole surface for a scalar space.
VecX assemble_load(const SurfaceGeometry& geometry, const ElementColoring& coloring,
                   const ScalarSpace& space, const PointFunction& f);

/// Adds c_mass (u, v) + c_stiffness (grad u, grad v) on block (field, 0) x (field, 0) of a
/// single-component scalar field of `matrix`, element loop coloured and parallel.
void add_mass_stiffness(SystemMatrix& matrix, const SurfaceGeometry& geometry,
                        const ElementColoring& coloring, Index field, Real c_mass,
                        Real c_stiffness);

/// add_mass_stiffness and the load (f, phi_i) of the field's space added to b (its n_dofs
/// entries), in one pass over the geometry: what a problem assembled once needs.
void add_mass_stiffness_and_load(SystemMatrix& matrix, VecX& b, const SurfaceGeometry& geometry,
                                 const ElementColoring& coloring, Index field, Real c_mass,
                                 Real c_stiffness, const PointFunction& f);

}  // namespace vesicle
