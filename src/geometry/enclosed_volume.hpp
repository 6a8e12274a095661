#pragma once
// The enclosed volume V(X) = (1/3) int x . nu of the P2 surface as a function of its nodes X,
// and its first variation. On a curved P2 element x . nu dA = x . (d_1 X x d_2 X) dxi is a
// polynomial of degree 4 in the reference coordinates, and so is Y . nu dA for a P2 field Y:
// a rule of degree >= 4 integrates both exactly, and V is a cubic polynomial of the nodes with
// V(X + Y) = V(X) + int Y . nu + O(|Y|^2).
#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// The blocked (P2)^3 vector c (component i of node a at i n + a, n P2 nodes) with
/// c^T Y = int Y . nu on the surface: dV/dX, the constraint functional of a conserved volume.
/// Needs GeometryCache::full. Summed element by element in order (thread-count independent).
VecX volume_variation(const SurfaceGeometry& geometry);

/// V(X + Y) for a blocked (P2)^3 displacement Y of the nodes X of `geometry`, by its rule,
/// without building the moved surface. Y = 0 gives geometry.volume() up to round-off.
Real volume_after(const SurfaceGeometry& geometry, const VecX& Y);

}  // namespace vesicle
