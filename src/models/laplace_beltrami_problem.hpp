#pragma once
// The verification problem -Lap_S f + f = g on a closed P2 surface (MODEL.md 7), read top-down
// like deal.II step-38: make the surface, assemble, solve, compute the error, run a study.
#include <string>
#include <vector>

#include "common/types.hpp"

namespace vesicle {

/// The two exact problems of the foundation's verification.
enum class LaplaceBeltramiSurface {
  sphere,    ///< unit sphere, f = xyz + x (spherical harmonics of degrees 3 and 1), g = 13 xyz + 3 x
  ellipsoid  ///< ellipsoid (1, 0.8, 0.6), same f, g = -Lap_S f + f computed from the exact surface
};

/// Time of each phase of one solve, seconds.
struct LaplaceBeltramiPhases {
  Real mesh = 0;      ///< icosphere (or ellipsoid) connectivity and P2 node positions
  Real geometry = 0;  ///< SurfaceGeometry: element checks (GeometryCache::none)
  Real assembly = 0;  ///< colouring, sparsity pattern, matrix and load vector
  Real solve = 0;     ///< analysis, factorization, solve and residual check
  Real error = 0;     ///< L2 and H1 errors
  Real total = 0;     ///< all of the above
};

/// Result of one solve on one mesh level.
struct LaplaceBeltramiResult {
  int level = 0;
  Real h = 0;          ///< largest edge length of the vertex triangulation
  Index dofs = 0;
  Real l2_error = 0;   ///< ||f_h - f o lift||_{L2(S_h)}
  Real h1_error = 0;   ///< ||grad_{S_h} f_h - (P grad f) o lift||_{L2(S_h)}
  LaplaceBeltramiPhases seconds;      ///< wall time
  LaplaceBeltramiPhases cpu_seconds;  ///< process CPU time (all threads): unlike the wall
                                      ///< time, not inflated when other jobs share the cores
};

struct LaplaceBeltramiOptions {
  int quadrature_degree = 8;
  std::string solver = "cholmod";  ///< symmetric positive definite: Cholesky
};

/// Solves on the icosphere (or its image on the ellipsoid) of the given level with P2 elements
/// on the P2 surface, and measures the errors against the exact solution, taken at the lift of
/// each quadrature point onto the exact surface (radial projection for the sphere; for the
/// ellipsoid diag(a,b,c) applied to the radial projection of diag(a,b,c)^{-1} x).
LaplaceBeltramiResult solve_laplace_beltrami(LaplaceBeltramiSurface surface, int level,
                                             const LaplaceBeltramiOptions& options = {});

/// Runs levels first..last (inclusive).
std::vector<LaplaceBeltramiResult> laplace_beltrami_study(LaplaceBeltramiSurface surface,
                                                          int first_level, int last_level,
                                                          const LaplaceBeltramiOptions& options = {});

std::string to_string(LaplaceBeltramiSurface surface);

}  // namespace vesicle
