// Assembly: colouring, fixed-pattern block matrices, scalar forms, and thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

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
                               [](const QuadraturePointGeometry&) { return 1.0; });
  EXPECT_NEAR(b.sum(), f.geometry.area(), 1e-12);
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
