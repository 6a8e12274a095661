// Assembly: colouring, fixed-pattern block matrices, scalar forms, and thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <set>

#include "assembly/scalar_forms.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

TEST(ElementColoring, NoTwoElementsOfAColourShareAVertex) {
  const SurfaceMeshData d = make_icosphere(3);
  const ElementColoring coloring(d.mesh);
  Index total = 0;
  for (const auto& color : coloring.colors()) {
    std::set<Index> seen;
    for (Index t : color) {
      for (Index v : d.mesh.triangle(t)) ASSERT_TRUE(seen.insert(v).second) << "triangle " << t;
    }
    total += static_cast<Index>(color.size());
  }
  EXPECT_EQ(total, d.mesh.n_triangles());
  EXPECT_LE(coloring.n_colors(), 13);  // greedy bound: max vertex-neighbouring triangles + 1
}

struct Fixture {
  Fixture()
      : d(make_icosphere(3)),
        geometry(d.mesh, d.nodes, triangle_quadrature(8)),
        coloring(d.mesh),
        p2(d.mesh, LagrangeOrder::P2),
        p1(d.mesh, LagrangeOrder::P1),
        layout({{"f", &p2, 1}, {"p", &p1, 1}}) {}
  SurfaceMeshData d;
  SurfaceGeometry geometry;
  ElementColoring coloring;
  ScalarSpace p2, p1;
  BlockLayout layout;
};

TEST(ScalarForms, MassIntegratesOneAndStiffnessKillsConstants) {
  Fixture f;
  SystemMatrix M(f.layout, {{0, 0, 0, 0}});
  add_mass_stiffness(M, f.geometry, f.coloring, 0, 1.0, 0.0);
  const Index n = f.p2.n_dofs();
  const VecX one = VecX::Ones(f.layout.size());
  // 1^T M 1 = area of S_h.
  EXPECT_NEAR(one.dot(M.matrix() * one), f.geometry.area(), 1e-12);
  SystemMatrix K(f.layout, {{0, 0, 0, 0}});
  add_mass_stiffness(K, f.geometry, f.coloring, 0, 0.0, 1.0);
  VecX constant = VecX::Zero(f.layout.size());
  constant.head(n).setConstant(3.0);
  EXPECT_LT((K.matrix() * constant).norm(), 1e-11);
  // Load of f = 1 gives the lumped areas, summing to the area.
  const VecX b = assemble_load(f.geometry, f.coloring, f.p2,
                               [](const SurfacePoint&) { return 1.0; });
  EXPECT_NEAR(b.sum(), f.geometry.area(), 1e-12);
}

TEST(ScalarForms, StiffnessFromTheInverseMetricEqualsTheSurfaceGradientForm) {
  // The element loop integrates dphi^T g^{-1} dphi; the cached surface gradients give the same
  // matrix as sum JxW G^T G.
  Fixture f;
  SystemMatrix K(f.layout, {{0, 0, 0, 0}});
  add_mass_stiffness(K, f.geometry, f.coloring, 0, 0.0, 1.0);
  SystemMatrix expected(f.layout, {{0, 0, 0, 0}});
  for (Index t = 0; t < f.geometry.n_elements(); ++t) {
    Eigen::Matrix<double, 6, 6> local = Eigen::Matrix<double, 6, 6>::Zero();
    for (Index q = 0; q < f.geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = f.geometry.at(t, q);
      local += g.JxW * g.grad_p2.transpose() * g.grad_p2;
    }
    expected.add(t, 0, 0, 0, 0, local);
  }
  EXPECT_LT((K.matrix() - expected.matrix()).norm(), 1e-13 * expected.matrix().norm());
}

TEST(ScalarForms, SameMatrixWithoutTheGeometryCache) {
  Fixture f;
  const SurfaceGeometry light(f.d.mesh, f.d.nodes, triangle_quadrature(8), GeometryCache::none);
  SystemMatrix cached(f.layout, {{0, 0, 0, 0}});
  SystemMatrix uncached(f.layout, {{0, 0, 0, 0}});
  add_mass_stiffness(cached, f.geometry, f.coloring, 0, 1.0, 1.0);
  add_mass_stiffness(uncached, light, f.coloring, 0, 1.0, 1.0);
  for (Index k = 0; k < cached.matrix().nonZeros(); ++k) {
    ASSERT_EQ(cached.matrix().valuePtr()[k], uncached.matrix().valuePtr()[k]) << "entry " << k;
  }
}

TEST(ScalarForms, OnePassForMatrixAndLoadGivesWhatTwoPassesGive) {
  Fixture f;
  const SurfaceGeometry light(f.d.mesh, f.d.nodes, triangle_quadrature(8), GeometryCache::none);
  const PointFunction load = [](const SurfacePoint& g) { return g.x[0] * g.x[1] + g.nu[2]; };
  SystemMatrix two_passes(f.layout, {{0, 0, 0, 0}}, ValuePositions::searched);
  add_mass_stiffness(two_passes, light, f.coloring, 0, 1.0, 2.0);
  const VecX b_two_passes = assemble_load(light, f.coloring, f.p2, load);
  SystemMatrix one_pass(f.layout, {{0, 0, 0, 0}}, ValuePositions::searched);
  VecX b = VecX::Zero(f.p2.n_dofs());
  add_mass_stiffness_and_load(one_pass, b, light, f.coloring, 0, 1.0, 2.0, load);
  for (Index k = 0; k < one_pass.matrix().nonZeros(); ++k) {
    ASSERT_EQ(one_pass.matrix().valuePtr()[k], two_passes.matrix().valuePtr()[k]) << k;
  }
  for (Index i = 0; i < b.size(); ++i) ASSERT_EQ(b[i], b_two_passes[i]) << "dof " << i;
  EXPECT_GT(b.cwiseAbs().maxCoeff(), 0.0);
  VecX wrong_size = VecX::Zero(f.layout.size());
  EXPECT_THROW(add_mass_stiffness_and_load(one_pass, wrong_size, light, f.coloring, 0, 1.0, 2.0,
                                           load),
               Error);
}

TEST(SystemMatrix, PatternIsTheElementCouplings) {
  // Entry (i, j) of a P2-P2 block exists exactly when DoFs i and j share an element.
  Fixture f;
  SystemMatrix A(f.layout, {{0, 0, 0, 0}});
  std::set<std::pair<Index, Index>> coupled;
  for (Index t = 0; t < f.d.mesh.n_triangles(); ++t) {
    for (Index i : f.p2.element_dofs(t)) {
      for (Index j : f.p2.element_dofs(t)) coupled.insert({i, j});
    }
  }
  EXPECT_EQ(A.matrix().nonZeros(), static_cast<Index>(coupled.size()));
  for (const auto& [i, j] : coupled) ASSERT_GE(A.find(i, j), 0) << i << ", " << j;
}

TEST(SystemMatrix, PatternHoldsOnlyTheCoupledBlocks) {
  Fixture f;
  SystemMatrix A(f.layout, {{0, 0, 0, 0}, {0, 0, 1, 0}});
  const Index p0 = f.layout.offset(1);
  // f-f and f-p blocks exist, p-f and p-p do not.
  EXPECT_GE(A.find(0, 0), 0);
  EXPECT_GE(A.find(0, p0), 0);
  EXPECT_EQ(A.find(p0, 0), -1);
  EXPECT_EQ(A.find(p0, p0), -1);
  const Index nnz = A.matrix().nonZeros();
  add_mass_stiffness(A, f.geometry, f.coloring, 0, 1.0, 1.0);
  A.set_zero();
  add_mass_stiffness(A, f.geometry, f.coloring, 0, 1.0, 1.0);
  EXPECT_EQ(A.matrix().nonZeros(), nnz);  // values change, the pattern never does
}

// Element matrices with random entries everywhere (coupled blocks or not), the same for every
// call with the same seed.
std::vector<ElementMatrix> random_element_matrices(const BlockLayout& layout, Index n_elements) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  std::vector<ElementMatrix> L(n_elements, ElementMatrix(layout.element_size(),
                                                         layout.element_size()));
  for (ElementMatrix& m : L) m = m.unaryExpr([&](double) { return entry(generator); });
  return L;
}

TEST(SystemMatrix, AddElementScattersTheCoupledBlocksWithCachedOrSearchedPositions) {
  // Two-component P2 field v and P1 field p; v-v only component-diagonal, v-p and p-v full,
  // no p-p: the element matrices' other entries must be dropped.
  const SurfaceMeshData d = make_icosphere(1);
  const ScalarSpace p2(d.mesh, LagrangeOrder::P2), p1(d.mesh, LagrangeOrder::P1);
  const BlockLayout layout({{"v", &p2, 2}, {"p", &p1, 1}});
  std::vector<BlockCoupling> couplings = diagonal_components(layout, 0, 0);
  for (const auto& more : {all_components(layout, 0, 1), all_components(layout, 1, 0)}) {
    couplings.insert(couplings.end(), more.begin(), more.end());
  }
  const std::vector<ElementMatrix> L = random_element_matrices(layout, d.mesh.n_triangles());
  // Reference: each coupled entry of each element matrix added at its global (row, column).
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(layout.size(), layout.size());
  for (Index t = 0; t < d.mesh.n_triangles(); ++t) {
    for (const BlockCoupling& c : couplings) {
      const ScalarSpace& rs = *layout.field(c.row_field).space;
      const ScalarSpace& cs = *layout.field(c.col_field).space;
      for (int i = 0; i < rs.dofs_per_element(); ++i) {
        for (int j = 0; j < cs.dofs_per_element(); ++j) {
          expected(layout.global(c.row_field, c.row_component, rs.element_dofs(t)[i]),
                   layout.global(c.col_field, c.col_component, cs.element_dofs(t)[j])) +=
              L[t](layout.element_offset(c.row_field, c.row_component) + i,
                   layout.element_offset(c.col_field, c.col_component) + j);
        }
      }
    }
  }
  for (ValuePositions positions : {ValuePositions::cached, ValuePositions::searched}) {
    SystemMatrix A(layout, couplings, positions);
    for (int repeat = 0; repeat < 2; ++repeat) {  // the positions serve every assembly
      A.set_zero();
      for (Index t = 0; t < d.mesh.n_triangles(); ++t) A.add_element(t, L[t]);
      EXPECT_LT((Eigen::MatrixXd(A.matrix()) - expected).cwiseAbs().maxCoeff(), 1e-14);
    }
    EXPECT_EQ(A.find(layout.offset(1), layout.offset(1)), -1);  // no p-p block
    EXPECT_EQ(A.find(0, layout.offset(0, 1)), -1);               // no v_0-v_1 block
  }
}

TEST(SystemMatrix, AddingAnUncoupledBlockThrowsNamingIt) {
  Fixture f;
  SystemMatrix A(f.layout, {{0, 0, 0, 0}});
  const Eigen::Matrix3d local = Eigen::Matrix3d::Ones();
  try {
    A.add(0, 1, 0, 1, 0, local);
    FAIL() << "no error for the block (p, p)";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no block (p 0, p 0)"), std::string::npos) << e.what();
  }
}

TEST(SystemMatrix, AddElementVectorFollowsTheElementNumbering) {
  Fixture f;
  VecX b = VecX::Zero(f.layout.size());
  VecX expected = VecX::Zero(f.layout.size());
  for (Index t = 0; t < f.d.mesh.n_triangles(); ++t) {
    ElementVector r(f.layout.element_size());
    for (int k = 0; k < r.size(); ++k) r[k] = 1.0 + k + 0.01 * t;
    add_element_vector(b, f.layout, t, r);
    for (int a = 0; a < 6; ++a) expected[f.p2.element_dofs(t)[a]] += r[a];
    for (int c = 0; c < 3; ++c) expected[f.layout.offset(1) + f.p1.element_dofs(t)[c]] += r[6 + c];
  }
  EXPECT_LT((b - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Assembly, SameMatrixWithOneAndTwoThreads) {
  Fixture f;
  auto assemble = [&](int threads) {
    omp_set_num_threads(threads);
    SystemMatrix A(f.layout, {{0, 0, 0, 0}});
    add_mass_stiffness(A, f.geometry, f.coloring, 0, 1.0, 1.0);
    return SparseMatrix(A.matrix());
  };
  const SparseMatrix one = assemble(1);
  const SparseMatrix two = assemble(2);
  ASSERT_EQ(one.nonZeros(), two.nonZeros());
  for (Index k = 0; k < one.nonZeros(); ++k) {
    ASSERT_EQ(one.valuePtr()[k], two.valuePtr()[k]) << "entry " << k;
  }
}

}  // namespace
}  // namespace vesicle
