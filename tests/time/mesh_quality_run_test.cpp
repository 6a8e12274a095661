// Why the smallest angle of a furrowing run falls, and why edge swaps cannot hold it
// (docs/results/mesh_quality.md): the neck shrinks the circumference and, the area being kept,
// stretches the surface along the meridians, so the triangles at the neck become needles with a
// short azimuthal edge; every swap of a needle's edges lowers the smaller angle of its pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mesh/edge_swap.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "run_fixtures.hpp"

namespace vesicle {
namespace {

// The paper's phi0 case (Re 3, k 0.02) at eps 0.05, alpha 14.142 (docs/results/mesh_quality.md
// measures it on level 3) on a level-2 sphere, tau 0.005 to t = 1.5 (T(-5) of level 2 comes
// later, the neck being under-resolved).
SimulationSettings furrowing(MeshRedistribution redistribution) {
  SimulationSettings s;
  s.model.eps = 0.05;
  s.model.m = 1e-3;
  s.model.Re = 3;
  s.model.k = {0.02, 0.02};
  s.model.redistribution = redistribution;
  s.alpha = 14.142;
  s.tau = 0.005;
  s.linear_solver = "umfpack";
  return s;
}

constexpr Real kBound = 25;  // degrees: below it by t = 1.5 on level 2

TEST(MeshQualityRun, TheNeckThinsTrianglesIntoNeedlesThatNoSwapRaises) {
  for (const MeshRedistribution redistribution :
       {MeshRedistribution::incremental, MeshRedistribution::balance}) {
    Simulation simulation(make_icosphere(2), furrowing(redistribution));
    const Real initial = simulation.initialize().min_angle;
    for (int n = 0; n < 300; ++n) simulation.step();
    const TriangleMesh& mesh = simulation.surface().mesh();
    const Points& X = simulation.surface().geometry().nodes();
    const std::vector<SwapQuality> quality = edge_swap_qualities(mesh, X);
    auto x = [&](Index v) -> Vec3 { return X.row(v).transpose(); };
    int thin = 0, raised = 0;
    Real worst_aspect = 1e9, worst_azimuth = 0, widest = 0;
    for (Index t = 0; t < mesh.n_triangles(); ++t) {
      const auto& v = mesh.triangle(t);
      Real smallest = 180;
      int apex = 0;
      for (int j = 0; j < 3; ++j) {
        const Real a = angle_degrees(x(v[(j + 1) % 3]) - x(v[j]), x(v[(j + 2) % 3]) - x(v[j]));
        if (a < smallest) smallest = a, apex = j;
      }
      if (smallest >= kBound) continue;
      ++thin;
      // The edge opposite the smallest angle: short, and azimuthal (perpendicular to the axis x
      // of phi0's furrow); the two others at least twice as long.
      const Vec3 opposite = x(v[(apex + 2) % 3]) - x(v[(apex + 1) % 3]);
      const Real other = std::min((x(v[(apex + 1) % 3]) - x(v[apex])).norm(),
                                  (x(v[(apex + 2) % 3]) - x(v[apex])).norm());
      worst_aspect = std::min(worst_aspect, other / opposite.norm());
      worst_azimuth = std::max(worst_azimuth, std::abs(opposite.x()) / opposite.norm());
      widest = std::max(widest, std::abs((x(v[0]) + x(v[1]) + x(v[2])).x()) / 3);
      for (int j = 0; j < 3; ++j) {
        const SwapQuality& q = quality[mesh.triangle_edge(t, j)];
        raised += q.swappable && q.min_angle_after > q.min_angle_before;
      }
    }
    std::printf("%s, level 2, t = %.2f: min angle %.2f -> %.2f degrees; %d triangles below %.0f, "
                "long edges >= %.2f x the short one, short edge |e_x|/|e| <= %.3f, centroids at "
                "|x| <= %.3f; %d of their edges have a swap that raises the angle\n",
                redistribution == MeshRedistribution::incremental ? "incremental" : "balance",
                simulation.time(), initial, simulation.diagnostics().min_angle, thin, kBound,
                worst_aspect, worst_azimuth, widest, raised);
    EXPECT_GT(initial, 54);
    EXPECT_GT(thin, 0);
    EXPECT_GT(worst_aspect, 2.0);
    EXPECT_LT(worst_azimuth, 0.1);
    EXPECT_LT(widest, 0.3);
    EXPECT_EQ(raised, 0);
  }
}

}  // namespace
}  // namespace vesicle
