#include "assembly/scalar_forms.hpp"

namespace vesicle {

namespace {

// Shape function values (N) and reference gradients (N x 2) of one order at every point of the
// rule, from the reference tables.
template <int N>
struct ShapeTables {
  const std::vector<Eigen::Matrix<double, N, 1>>& values;
  const std::vector<Eigen::Matrix<double, N, 2>>& gradients;
};

ShapeTables<6> p2_tables(const SurfaceGeometry& geometry) {
  return {geometry.tables().p2_values, geometry.tables().p2_gradients};
}
ShapeTables<3> p1_tables(const SurfaceGeometry& geometry) {
  return {geometry.tables().p1_values, geometry.tables().p1_gradients};
}

template <int N>
VecX load(const SurfaceGeometry& geometry, const ElementColoring& coloring,
          const ScalarSpace& space, const PointFunction& f, const ShapeTables<N>& shapes) {
  VecX b = VecX::Zero(space.n_dofs());
  for_each_element(coloring, [&](Index t) {
    const ElementNodes X = geometry.element_nodes(t);
    Eigen::Matrix<double, N, 1> local = Eigen::Matrix<double, N, 1>::Zero();
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const SurfacePoint g = geometry.surface_point(X, q);
      local += (f(g) * g.JxW) * shapes.values[q];
    }
    const auto dofs = space.element_dofs(t);
    for (int i = 0; i < N; ++i) b[dofs[i]] += local[i];
  });
  return b;
}

// With f given, also the load (f, phi_i) into *b.
template <int N>
void mass_stiffness(SystemMatrix& matrix, const SurfaceGeometry& geometry,
                    const ElementColoring& coloring, Index field, Real c_mass, Real c_stiffness,
                    const ShapeTables<N>& shapes, const PointFunction* f, VecX* b) {
  const ScalarSpace& space = *matrix.layout().field(field).space;
  for_each_element(coloring, [&](Index t) {
    const ElementNodes X = geometry.element_nodes(t);
    Eigen::Matrix<double, N, N> local = Eigen::Matrix<double, N, N>::Zero();
    Eigen::Matrix<double, N, 1> local_load = Eigen::Matrix<double, N, 1>::Zero();
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const SurfacePoint g = geometry.surface_point(X, q);
      const auto& N_q = shapes.values[q];
      const auto& D_q = shapes.gradients[q];
      // (grad_S phi_b, grad_S phi_a) = dphi_a^T g^{-1} dphi_b, as J^T J = g (MODEL.md 1): the
      // 3D surface gradients are never formed.
      const Eigen::Matrix<double, N, 2> DG = (c_stiffness * g.JxW) * (D_q * g.g_inv);
      local.noalias() += DG * D_q.transpose();
      local.noalias() += (c_mass * g.JxW) * N_q * N_q.transpose();
      if (f != nullptr) local_load += ((*f)(g) * g.JxW) * N_q;
    }
    matrix.add(t, field, 0, field, 0, local);
    if (f != nullptr) {
      const auto dofs = space.element_dofs(t);
      for (int i = 0; i < N; ++i) (*b)[dofs[i]] += local_load[i];
    }
  });
}

}  // namespace

VecX assemble_load(const SurfaceGeometry& geometry, const ElementColoring& coloring,
                   const ScalarSpace& space, const PointFunction& f) {
  if (space.order() == LagrangeOrder::P2) {
    return load(geometry, coloring, space, f, p2_tables(geometry));
  }
  return load(geometry, coloring, space, f, p1_tables(geometry));
}

void add_mass_stiffness(SystemMatrix& matrix, const SurfaceGeometry& geometry,
                        const ElementColoring& coloring, Index field, Real c_mass,
                        Real c_stiffness) {
  if (matrix.layout().field(field).space->order() == LagrangeOrder::P2) {
    mass_stiffness(matrix, geometry, coloring, field, c_mass, c_stiffness, p2_tables(geometry),
                   nullptr, nullptr);
  } else {
    mass_stiffness(matrix, geometry, coloring, field, c_mass, c_stiffness, p1_tables(geometry),
                   nullptr, nullptr);
  }
}

void add_mass_stiffness_and_load(SystemMatrix& matrix, VecX& b, const SurfaceGeometry& geometry,
                                 const ElementColoring& coloring, Index field, Real c_mass,
                                 Real c_stiffness, const PointFunction& f) {
  const ScalarSpace& space = *matrix.layout().field(field).space;
  VESICLE_CHECK(b.size() == space.n_dofs(), "load vector has " << b.size()
                                                                << " entries, the space "
                                                                << space.n_dofs());
  if (space.order() == LagrangeOrder::P2) {
    mass_stiffness(matrix, geometry, coloring, field, c_mass, c_stiffness, p2_tables(geometry),
                   &f, &b);
  } else {
    mass_stiffness(matrix, geometry, coloring, field, c_mass, c_stiffness, p1_tables(geometry),
                   &f, &b);
  }
}

}  // namespace vesicle
