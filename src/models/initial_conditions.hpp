#pragma once
// Initial phase fields of MODEL.md 5, as nodal P2 vectors (one value per row of `nodes`).
#include <cstdint>
#include <vector>

#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// phi0(x) = tanh(alpha x_1) at every node (x_1 = the x coordinate): two halves split by the
/// great circle x = 0 on the unit sphere. The paper uses alpha = 100.
VecX phi0(const Points& nodes, Real alpha);

/// The random Gaussian pattern phi1 and how it was built.
struct Phi1 {
  VecX phi;                  ///< nodal values
  int n_gaussians = 0;       ///< number of Gaussians N + 1 (= centers.size())
  std::vector<Vec3> centers; ///< the unit vectors x_0, ..., x_N
};

/// The first `count` points of the reproducible uniform sequence on the unit sphere for `seed`:
/// each point takes two raw outputs r1, r2 of std::mt19937_64(seed), maps them by hand to
/// u = (r >> 11) * 2^-53 in [0, 1) (the standard fixes the raw outputs, not its distributions),
/// and sets z = 2 u1 - 1, angle = 2 pi u2,
/// x = (sqrt(1 - z^2) cos angle, sqrt(1 - z^2) sin angle, z)
/// (Archimedes: z uniform gives the uniform area measure). The sequence for count n is the prefix
/// of that for count n + 1.
std::vector<Vec3> uniform_sphere_points(int count, std::uint64_t seed);

/// phi1(x) = clip(-1 + sum_{i=0}^{N} exp(-beta/2 |x - x_i|^2), -1, 1) at a point.
Real phi1_value(const Vec3& x, const std::vector<Vec3>& centers, Real beta);

/// Area of { phi1 > 0 } on the surface: the sum of the quadrature weights JxW of the quadrature
/// points where phi1, evaluated pointwise at the quadrature point, is > 0.
Real phi1_positive_area(const SurfaceGeometry& geometry, const std::vector<Vec3>& centers,
                        Real beta);

/// phi1 at every node (MODEL.md 5), centres from uniform_sphere_points(n_gaussians, seed).
///  - n_gaussians > 0: that many Gaussians (N + 1 = n_gaussians).
///  - n_gaussians == 0: automatic, the smallest number of Gaussians for which the area where
///    phi1 > 0 (phi1_positive_area on geometry_for_area) is at least half the surface area. The
///    area is non-decreasing in the number of Gaussians (the centres are nested and every
///    Gaussian is positive), so the first count that reaches half is the smallest.
/// geometry_for_area is needed (non-null) only for the automatic choice. Throws vesicle::Error
/// for beta <= 0, n_gaussians < 0, a missing geometry, or if 100000 Gaussians do not reach half
/// the area.
Phi1 phi1(const Points& nodes, const SurfaceGeometry* geometry_for_area, Real beta,
          int n_gaussians, std::uint64_t seed);

/// A constant phase field of n values.
VecX constant_phase(Index n, Real value);

}  // namespace vesicle
