#pragma once
// Element matrices and vectors of the basic scalar surface forms on the curved P2 surface, and
// their global assembly into a fixed-pattern SystemMatrix.
#include <functional>

#include "assembly/element_coloring.hpp"
#include "assembly/system_matrix.hpp"
#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// Shape function values of one order at quadrature point q (size 3 or 6).
Eigen::VectorXd shape_values(const SurfaceGeometry& geometry, LagrangeOrder order, Index q);
/// Surface gradients of the shape functions of one order at quadrature point q of element t
/// (3 x 3 or 3 x 6, column a = grad_S phi_a).
Eigen::MatrixXd shape_gradients(const SurfaceGeometry& geometry, LagrangeOrder order, Index t,
                                Index q);

/// Element mass matrix (phi_j, psi_i) on element t: rows `row` shape functions, columns `col`.
Eigen::MatrixXd element_mass(const SurfaceGeometry& geometry, Index t, LagrangeOrder row,
                             LagrangeOrder col);
/// Element Laplace-Beltrami stiffness matrix (grad_S phi_j, grad_S phi_i) for one order.
Eigen::MatrixXd element_stiffness(const SurfaceGeometry& geometry, Index t, LagrangeOrder order);

/// Scalar function of the geometry at a quadrature point (position, normal, ...).
using PointFunction = std::function<Real(const QuadraturePointGeometry&)>;

/// Load vector (f, phi_i) over the whole surface for a scalar space.
VecX assemble_load(const SurfaceGeometry& geometry, const ElementColoring& coloring,
                   const ScalarSpace& space, const PointFunction& f);

/// Adds c_mass (u, v) + c_stiffness (grad u, grad v) on block (field, 0) x (field, 0) of a
/// single-component scalar field of `matrix`, element loop coloured and parallel.
void add_mass_stiffness(SystemMatrix& matrix, const SurfaceGeometry& geometry,
                        const ElementColoring& coloring, Index field, Real c_mass,
                        Real c_stiffness);

}  // namespace vesicle
