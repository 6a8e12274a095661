#pragma once
// Maps onto the analytic surfaces the mesh generators triangulate. Refinement places new nodes on
// the current P2 surface (MODEL.md 8), whose curvature is that of the coarse mesh: a band refined
// at t = 0 from a level-2 sphere has K between 0.78 and 1.40 instead of 1. The initial
// adaptation puts its new nodes on the exact initial surface with these maps instead, so that the
// band starts as accurate as a uniform mesh of its spacing.
#include <functional>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// A map of the points near a surface onto it (identity on the surface).
using SurfaceRetraction = std::function<Vec3(const Vec3&)>;

/// The radial projection onto the sphere of the given radius about the origin (make_icosphere).
SurfaceRetraction sphere_retraction(Real radius);
/// x -> D (D^-1 x) / |D^-1 x|, D = diag(a, b, c): the point of the ellipsoid with the same
/// parameter on the unit sphere as x, the parametrization of make_ellipsoid.
SurfaceRetraction ellipsoid_retraction(Real a, Real b, Real c);
/// The closest point on the torus of make_torus (about the z axis, radii R > r): the point at
/// distance r from the nearest point of the core circle, towards x.
SurfaceRetraction torus_retraction(Real R, Real r);

/// The P2 nodes of `mesh` on the surface of `exact`: each vertex of X retracted, each edge node
/// the retraction of the midpoint of its edge's (retracted) vertices, as the generators place
/// them. Retracting the edge nodes of X instead would keep them where the coarse P2 map put
/// them, off the midpoints of the new edges, and the P2 map's curvature is very sensitive to that
/// (MODEL.md 3.3). X: one row per P2 node of mesh.
Points place_on_surface(const TriangleMesh& mesh, const Points& X, const SurfaceRetraction& exact);

}  // namespace vesicle
