#include "analysis/icosphere_nesting.hpp"

#include <algorithm>
#include <utility>

#include "common/error.hpp"
#include "fe/lagrange.hpp"

namespace vesicle {

namespace {

/// Barycentric coordinates (l0, l1, l2) in the coarse triangle of the corners of a fine one.
using Corners = std::array<Vec3, 3>;

/// A point as a combination of coarse vertices (global numbers, weights > 0), sorted by vertex:
/// the same for the two coarse triangles that share an edge the point lies on.
std::vector<std::pair<Index, Real>> as_vertex_combination(const TriangleMesh::Triangle& t,
                                                          const Vec3& l) {
  std::vector<std::pair<Index, Real>> c;
  for (int k = 0; k < 3; ++k) {
    if (l[k] != 0) c.emplace_back(t[k], l[k]);
  }
  std::sort(c.begin(), c.end());
  return c;
}

}  // namespace

IcosphereNesting::IcosphereNesting(const TriangleMesh& coarse, int coarse_level,
                                   const TriangleMesh& fine, int fine_level)
    : coarse_(&coarse) {
  VESICLE_CHECK(0 <= coarse_level && coarse_level <= fine_level,
                "icosphere nesting needs 0 <= coarse level <= fine level, got "
                    << coarse_level << " and " << fine_level);
  // Descend the refinement: parent[t] is the coarse ancestor of triangle t of the current level.
  std::vector<Index> parent(coarse.n_triangles());
  std::vector<Corners> corners(coarse.n_triangles(),
                               Corners{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()});
  for (Index t = 0; t < coarse.n_triangles(); ++t) parent[t] = t;
  for (int level = coarse_level; level < fine_level; ++level) {
    std::vector<Index> child_parent;
    std::vector<Corners> child_corners;
    child_parent.reserve(4 * parent.size());
    child_corners.reserve(4 * parent.size());
    for (std::size_t t = 0; t < parent.size(); ++t) {
      const auto& [c0, c1, c2] = corners[t];
      const Vec3 m01 = (c0 + c1) / 2, m12 = (c1 + c2) / 2, m20 = (c2 + c0) / 2;
      for (const Corners& child :
           {Corners{c0, m01, m20}, Corners{c1, m12, m01}, Corners{c2, m20, m12},
            Corners{m01, m12, m20}}) {
        child_parent.push_back(parent[t]);
        child_corners.push_back(child);
      }
    }
    parent = std::move(child_parent);
    corners = std::move(child_corners);
  }
  VESICLE_CHECK(static_cast<Index>(parent.size()) == fine.n_triangles(),
                "icosphere nesting: level " << fine_level << " should have " << parent.size()
                                            << " triangles, the fine mesh has "
                                            << fine.n_triangles());

  nodes_.assign(fine.n_p2_nodes(), CoarsePoint{-1, Vec2::Zero()});
  std::vector<std::vector<std::pair<Index, Real>>> identity(fine.n_p2_nodes());
  for (Index t = 0; t < fine.n_triangles(); ++t) {
    const TriangleMesh::Triangle& ct = coarse.triangle(parent[t]);
    const Corners& c = corners[t];
    const std::array<Index, 6> dofs = fine.p2_nodes(t);
    for (int a = 0; a < 6; ++a) {
      const Vec3 l = a < 3 ? c[a] : Vec3((c[a - 3] + c[(a - 2) % 3]) / 2);
      auto combination = as_vertex_combination(ct, l);
      if (a < 3 && combination.size() == 1) {
        VESICLE_CHECK(dofs[a] == combination[0].first,
                      "icosphere nesting: fine vertex " << dofs[a] << " sits on coarse vertex "
                                                        << combination[0].first
                                                        << " but has another number");
      }
      if (nodes_[dofs[a]].triangle < 0) {
        nodes_[dofs[a]] = {parent[t], Vec2(l[1], l[2])};
        identity[dofs[a]] = std::move(combination);
      } else {
        VESICLE_CHECK(identity[dofs[a]] == combination,
                      "icosphere nesting: fine P2 node " << dofs[a]
                                                         << " maps to two different coarse points");
      }
    }
  }
}

VecX IcosphereNesting::prolongate(const VecX& coarse_field, int components) const {
  const Index n_coarse = coarse_->n_p2_nodes();
  VESICLE_CHECK((components == 1 || components == 3) && coarse_field.size() == components * n_coarse,
                "prolongate: expected " << components << " x " << n_coarse
                                        << " coarse values, got " << coarse_field.size());
  const Index n_fine = n_fine_nodes();
  VecX fine(components * n_fine);
  for (Index i = 0; i < n_fine; ++i) {
    const CoarsePoint& p = nodes_[i];
    const std::array<Index, 6> dofs = coarse_->p2_nodes(p.triangle);
    const Eigen::VectorXd N = lagrange_values(LagrangeOrder::P2, p.xi);
    for (int c = 0; c < components; ++c) {
      Real value = 0;
      for (int a = 0; a < 6; ++a) value += N[a] * coarse_field[c * n_coarse + dofs[a]];
      fine[c * n_fine + i] = value;
    }
  }
  return fine;
}

}  // namespace vesicle
