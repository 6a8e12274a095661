#include "analysis/icosphere_nesting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "analysis/linear_reference_norm.hpp"
#include "common/error.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

using Function = std::function<Vec3(const Vec3&)>;

/// A (P2)^3 field of the coarse level: g at the positions of the P2 nodes on the coarse
/// *flat* triangles (vertices and straight edge midpoints), where g is evaluated.
VecX on_flat_coarse_nodes(const SurfaceMeshData& coarse, const Function& g) {
  const TriangleMesh& m = coarse.mesh;
  const Index n = m.n_p2_nodes();
  VecX f(3 * n);
  for (Index i = 0; i < n; ++i) {
    Vec3 y = coarse.nodes.row(i).transpose();
    if (i >= m.n_vertices()) {
      const auto& e = m.edge(i - m.n_vertices());
      y = (coarse.nodes.row(e[0]) + coarse.nodes.row(e[1])).transpose() / 2;
    }
    const Vec3 v = g(y);
    for (int c = 0; c < 3; ++c) f[c * n + i] = v[c];
  }
  return f;
}

/// The same function seen on the next finer level through the refinement, built from node
/// positions only (not from IcosphereNesting): a fine vertex is a coarse vertex or the radial
/// projection of a coarse edge midpoint (make_icosphere), whose flat coarse position is that
/// midpoint; a fine edge node sits at the flat midpoint of its fine vertices' flat positions.
VecX on_next_level(const SurfaceMeshData& coarse, const SurfaceMeshData& fine,
                   const Function& g) {
  const TriangleMesh& cm = coarse.mesh;
  std::map<std::array<long long, 3>, Vec3> flat_midpoint;  // keyed by the rounded projection
  auto key = [](const Vec3& x) {
    return std::array<long long, 3>{std::llround(x[0] * 1e9), std::llround(x[1] * 1e9),
                                    std::llround(x[2] * 1e9)};
  };
  for (Index e = 0; e < cm.n_edges(); ++e) {
    const Vec3 a = coarse.nodes.row(cm.edge(e)[0]), b = coarse.nodes.row(cm.edge(e)[1]);
    flat_midpoint[key((a + b).normalized())] = (a + b) / 2;
  }
  const TriangleMesh& fm = fine.mesh;
  std::vector<Vec3> y(fm.n_vertices());
  for (Index v = 0; v < fm.n_vertices(); ++v) {
    const Vec3 x = fine.nodes.row(v);
    y[v] = v < cm.n_vertices() ? x : flat_midpoint.at(key(x));
  }
  const Index n = fm.n_p2_nodes();
  VecX f(3 * n);
  for (Index i = 0; i < n; ++i) {
    Vec3 p = i < fm.n_vertices() ? y[i] : Vec3::Zero();
    if (i >= fm.n_vertices()) {
      const auto& e = fm.edge(i - fm.n_vertices());
      p = (y[e[0]] + y[e[1]]) / 2;
    }
    const Vec3 v = g(p);
    for (int c = 0; c < 3; ++c) f[c * n + i] = v[c];
  }
  return f;
}

Vec3 quadratic(const Vec3& y) {
  return {y[0] * y[1] - 2 * y[2] + 0.5, y[2] * y[2] + 3 * y[0], y[1] * y[1] - y[0] * y[2]};
}
Vec3 cubic(const Vec3& y) { return {y[0] * y[0] * y[0], y[1] * y[1] * y[2], y[0] * y[1] * y[2]}; }

TEST(IcosphereNesting, ProlongationReproducesWhatTheCoarseP2SpaceHolds) {
  for (int level : {0, 1, 2}) {
    SCOPED_TRACE("levels " + std::to_string(level) + " -> " + std::to_string(level + 1));
    const SurfaceMeshData coarse = make_icosphere(level), fine = make_icosphere(level + 1);
    const IcosphereNesting nesting(coarse.mesh, level, fine.mesh, level + 1);
    const LinearReferenceNorm norm(fine.mesh, fine.nodes);
    // A quadratic on the flat coarse triangles is a coarse P2 function: error zero.
    const VecX exact = on_next_level(coarse, fine, quadratic);
    const Real zero = norm.l2_norm(nesting.prolongate(on_flat_coarse_nodes(coarse, quadratic), 3) - exact, 3);
    EXPECT_LT(zero, 1e-13 * norm.l2_norm(exact, 3));
    // The scalar path: the first component alone.
    const Index nc = coarse.mesh.n_p2_nodes(), nf = fine.mesh.n_p2_nodes();
    const VecX coarse_x = on_flat_coarse_nodes(coarse, quadratic).head(nc);
    EXPECT_LT(norm.l2_norm(nesting.prolongate(coarse_x, 1) - exact.head(nf), 1), 1e-13);
    // A cubic is not: the error is its P2 interpolation error, clearly nonzero.
    const Real cubic_error =
        norm.l2_norm(nesting.prolongate(on_flat_coarse_nodes(coarse, cubic), 3) -
                         on_next_level(coarse, fine, cubic), 3);
    EXPECT_GT(cubic_error, 1e-4);
  }
}

TEST(IcosphereNesting, TwoLevelsAtOnceEqualTwoSingleLevels) {
  const SurfaceMeshData l1 = make_icosphere(1), l2 = make_icosphere(2), l3 = make_icosphere(3);
  const IcosphereNesting n13(l1.mesh, 1, l3.mesh, 3), n12(l1.mesh, 1, l2.mesh, 2),
      n23(l2.mesh, 2, l3.mesh, 3);
  const VecX f = on_flat_coarse_nodes(l1, cubic);
  const VecX direct = n13.prolongate(f, 3), stepwise = n23.prolongate(n12.prolongate(f, 3), 3);
  EXPECT_LT((direct - stepwise).lpNorm<Eigen::Infinity>(), 1e-14);
}

TEST(IcosphereNesting, CoarseVerticesKeepTheirNumbers) {
  const SurfaceMeshData coarse = make_icosphere(1), fine = make_icosphere(3);
  const IcosphereNesting nesting(coarse.mesh, 1, fine.mesh, 3);
  for (Index v = 0; v < coarse.mesh.n_vertices(); ++v) {
    const CoarsePoint& p = nesting.node(v);
    const auto& t = coarse.mesh.triangle(p.triangle);
    const Vec3 l(1 - p.xi[0] - p.xi[1], p.xi[0], p.xi[1]);
    int k = 0;
    l.maxCoeff(&k);
    EXPECT_EQ(t[k], v);
    EXPECT_EQ(l[k], 1.0);
  }
}

TEST(IcosphereNesting, RejectsMeshesThatAreNotNested) {
  const SurfaceMeshData coarse = make_icosphere(1), fine = make_icosphere(2);
  EXPECT_THROW(IcosphereNesting(coarse.mesh, 1, fine.mesh, 3), Error);  // wrong level
  EXPECT_THROW(IcosphereNesting(fine.mesh, 2, coarse.mesh, 1), Error);
  const IcosphereNesting nesting(coarse.mesh, 1, fine.mesh, 2);
  EXPECT_THROW(nesting.prolongate(VecX::Zero(5), 1), Error);
}

}  // namespace
}  // namespace vesicle
