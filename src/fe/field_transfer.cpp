#include "fe/field_transfer.hpp"

#include "common/error.hpp"

namespace vesicle {

namespace {

// The old P2 field with nodal values value(i) at the origin of a new node.
template <class Value>
auto p2_value(const NodeOrigin& origin, const TriangleMesh& old_mesh, const Value& value)
    -> decltype(value(Index{0})) {
  using Result = decltype(value(Index{0}));
  if (origin.old_node >= 0) return value(origin.old_node);
  VESICLE_ASSERT(origin.old_triangle >= 0);
  const Eigen::VectorXd N = lagrange_values(LagrangeOrder::P2, origin.xi);
  const auto dofs = old_mesh.p2_nodes(origin.old_triangle);
  Result sum = N[0] * value(dofs[0]);
  for (int a = 1; a < 6; ++a) sum += N[a] * value(dofs[a]);
  return sum;
}

void check_size(const VecX& field, Index expected, const char* what) {
  VESICLE_CHECK(field.size() == expected, "field transfer: the "
                                              << what << " field has " << field.size()
                                              << " values, expected " << expected);
}

}  // namespace

Points transfer_nodes(const MeshChange& change, const TriangleMesh& old_mesh,
                      const Points& old_nodes) {
  VESICLE_CHECK(old_nodes.rows() == old_mesh.n_p2_nodes(),
                "field transfer: " << old_nodes.rows() << " node positions, expected "
                                   << old_mesh.n_p2_nodes());
  Points nodes(change.mesh.n_p2_nodes(), 3);
  auto position = [&](Index i) -> Vec3 { return old_nodes.row(i).transpose(); };
  for (Index i = 0; i < nodes.rows(); ++i) {
    nodes.row(i) = p2_value(change.nodes[i], old_mesh, position).transpose();
  }
  return nodes;
}

VecX transfer_p2(const MeshChange& change, const TriangleMesh& old_mesh, const VecX& field,
                 int components) {
  const Index n_old = old_mesh.n_p2_nodes();
  const Index n_new = change.mesh.n_p2_nodes();
  check_size(field, components * n_old, "P2");
  VecX result(components * n_new);
  for (int c = 0; c < components; ++c) {
    auto value = [&](Index i) { return field[c * n_old + i]; };
    for (Index i = 0; i < n_new; ++i) {
      result[c * n_new + i] = p2_value(change.nodes[i], old_mesh, value);
    }
  }
  return result;
}

VecX transfer_p1(const MeshChange& change, const TriangleMesh& old_mesh, const VecX& field) {
  check_size(field, old_mesh.n_vertices(), "P1");
  VecX result(change.mesh.n_vertices());
  for (Index v = 0; v < change.mesh.n_vertices(); ++v) {
    const NodeOrigin& origin = change.nodes[v];
    if (origin.old_node >= 0 && origin.old_node < old_mesh.n_vertices()) {
      result[v] = field[origin.old_node];
      continue;
    }
    VESICLE_CHECK(origin.old_triangle >= 0,
                  "field transfer: new vertex " << v << " has no point on the old mesh");
    const Eigen::VectorXd N = lagrange_values(LagrangeOrder::P1, origin.xi);
    const auto& tri = old_mesh.triangle(origin.old_triangle);
    result[v] = N[0] * field[tri[0]] + N[1] * field[tri[1]] + N[2] * field[tri[2]];
  }
  return result;
}

}  // namespace vesicle
