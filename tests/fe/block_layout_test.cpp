// Tests for fe/scalar_space.hpp and fe/block_layout.hpp on a level-1 icosphere.
#include "fe/block_layout.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.hpp"
#include "fe/scalar_space.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

class BlockLayoutOnIcosphere : public ::testing::Test {
 protected:
  BlockLayoutOnIcosphere()
      : data_(make_icosphere(1)),
        p2_(data_.mesh, LagrangeOrder::P2),
        p1_(data_.mesh, LagrangeOrder::P1) {}

  SurfaceMeshData data_;
  ScalarSpace p2_;
  ScalarSpace p1_;
};

TEST_F(BlockLayoutOnIcosphere, MeshHasTheExpectedSize) {
  // 80 triangles, V - E + F = 2, 3F = 2E.
  EXPECT_EQ(data_.mesh.n_triangles(), 80);
  EXPECT_EQ(data_.mesh.n_edges(), 120);
  EXPECT_EQ(data_.mesh.n_vertices(), 42);
}

TEST_F(BlockLayoutOnIcosphere, ScalarSpacesCountTheirDofs) {
  EXPECT_EQ(p1_.n_dofs(), 42);
  EXPECT_EQ(p2_.n_dofs(), 42 + 120);
  EXPECT_EQ(p1_.dofs_per_element(), 3);
  EXPECT_EQ(p2_.dofs_per_element(), 6);
  EXPECT_EQ(p1_.order(), LagrangeOrder::P1);
  EXPECT_EQ(&p2_.mesh(), &data_.mesh);
}

TEST_F(BlockLayoutOnIcosphere, ElementDofsFollowTheMeshNumbering) {
  for (Index t = 0; t < data_.mesh.n_triangles(); ++t) {
    const auto p1 = p1_.element_dofs(t);
    const auto p2 = p2_.element_dofs(t);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(p1[a], data_.mesh.triangle(t)[a]);
      EXPECT_EQ(p2[a], data_.mesh.triangle(t)[a]);
      EXPECT_EQ(p2[3 + a], data_.mesh.n_vertices() + data_.mesh.triangle_edge(t, a));
    }
    for (int a = 0; a < p2_.dofs_per_element(); ++a) {
      EXPECT_GE(p2[a], 0);
      EXPECT_LT(p2[a], p2_.n_dofs());
    }
  }
}

TEST_F(BlockLayoutOnIcosphere, TaylorHoodSizesAndOffsets) {
  const BlockLayout layout({{"u", &p2_, 3}, {"p", &p1_, 1}});
  const Index n2 = p2_.n_dofs();  // 162
  const Index n1 = p1_.n_dofs();  // 42
  ASSERT_EQ(layout.n_fields(), 2);
  EXPECT_EQ(layout.field_index("u"), 0);
  EXPECT_EQ(layout.field_index("p"), 1);
  EXPECT_EQ(layout.field(0).name, "u");
  EXPECT_EQ(layout.field(1).components, 1);
  EXPECT_EQ(layout.field_size(0), 3 * n2);
  EXPECT_EQ(layout.field_size(1), n1);
  EXPECT_EQ(layout.size(), 3 * 162 + 42);
  EXPECT_EQ(layout.offset(0), 0);
  EXPECT_EQ(layout.offset(0, 1), n2);
  EXPECT_EQ(layout.offset(0, 2), 2 * n2);
  EXPECT_EQ(layout.offset(1), 3 * n2);
  EXPECT_EQ(layout.global(0, 2, 5), 2 * n2 + 5);
  EXPECT_EQ(layout.global(1, 0, n1 - 1), layout.size() - 1);
}

TEST_F(BlockLayoutOnIcosphere, GlobalNumberingIsABijection) {
  const BlockLayout layout({{"u", &p2_, 3}, {"p", &p1_, 1}});
  std::vector<int> hits(layout.size(), 0);
  for (Index f = 0; f < layout.n_fields(); ++f) {
    const FieldBlock& field = layout.field(f);
    for (int c = 0; c < field.components; ++c) {
      for (Index dof = 0; dof < field.space->n_dofs(); ++dof) {
        const Index g = layout.global(f, c, dof);
        ASSERT_GE(g, 0);
        ASSERT_LT(g, layout.size());
        ++hits[g];
      }
    }
  }
  for (Index g = 0; g < layout.size(); ++g) EXPECT_EQ(hits[g], 1) << "global dof " << g;
}

TEST_F(BlockLayoutOnIcosphere, ElementNumberingStacksFieldsAndComponentsLikeTheGlobalOne) {
  // The flow system's fields u (P2 x 3), p (P1), H (P2), Y (P2 x 3): 18 + 3 + 6 + 18 rows.
  const BlockLayout layout({{"u", &p2_, 3}, {"p", &p1_, 1}, {"H", &p2_, 1}, {"Y", &p2_, 3}});
  EXPECT_EQ(layout.element_size(), 45);
  EXPECT_EQ(layout.element_offset(0), 0);
  EXPECT_EQ(layout.element_offset(0, 2), 12);
  EXPECT_EQ(layout.element_offset(1), 18);
  EXPECT_EQ(layout.element_offset(2), 21);
  EXPECT_EQ(layout.element_offset(3, 1), 33);
  // Every element row belongs to exactly one (field, component, local DoF).
  std::vector<int> hits(layout.element_size(), 0);
  for (Index f = 0; f < layout.n_fields(); ++f) {
    for (int c = 0; c < layout.field(f).components; ++c) {
      for (int a = 0; a < layout.field(f).space->dofs_per_element(); ++a) {
        ++hits[layout.element_offset(f, c) + a];
      }
    }
  }
  for (int row = 0; row < layout.element_size(); ++row) EXPECT_EQ(hits[row], 1) << row;
}

TEST_F(BlockLayoutOnIcosphere, CahnHilliardPair) {
  const BlockLayout layout({{"phi", &p2_, 1}, {"mu", &p2_, 1}});
  EXPECT_EQ(layout.size(), 2 * p2_.n_dofs());
  EXPECT_EQ(layout.offset(layout.field_index("mu")), p2_.n_dofs());
}

TEST_F(BlockLayoutOnIcosphere, UnknownFieldNameThrowsNamingIt) {
  const BlockLayout layout({{"u", &p2_, 3}, {"p", &p1_, 1}});
  EXPECT_THROW(layout.field_index("phi"), Error);
  try {
    layout.field_index("pressure");
    FAIL() << "expected vesicle::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pressure"), std::string::npos) << e.what();
  }
}

TEST_F(BlockLayoutOnIcosphere, BadFieldsAreRejected) {
  EXPECT_THROW(BlockLayout({{"u", nullptr, 3}}), Error);
  EXPECT_THROW(BlockLayout({{"u", &p2_, 0}}), Error);
}

TEST(BlockLayout, EmptyLayoutHasSizeZero) {
  const BlockLayout layout({});
  EXPECT_EQ(layout.n_fields(), 0);
  EXPECT_EQ(layout.size(), 0);
}

}  // namespace
}  // namespace vesicle
