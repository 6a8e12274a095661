#pragma once
#include <cmath>
#include <numbers>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Ellipsoid (x/a)^2 + (y/b)^2 + (z/c)^2 = 1, centred at the origin, with semi-axes a, b, c
/// along x, y, z.
///
/// The unit icosphere of level L (make_icosphere: 20 * 4^L triangles, 10 * 4^L + 2 vertices) is
/// mapped by the linear map (x, y, z) -> (a x, b y, c z), applied to ALL P2 nodes. The edge nodes
/// are therefore the images of the great-circle arc midpoints (a smooth parametrization of the
/// ellipsoid by the sphere), not the midpoints of the ellipsoid's own geodesics; every P2 node
/// lies on the exact ellipsoid. A positive diagonal map keeps the outward orientation.
/// \note a = b = c = r gives make_icosphere(level, r) exactly.
/// Throws vesicle::Error for level < 0 or a non-positive (or non-finite) semi-axis.
SurfaceMeshData make_ellipsoid(int level, Real a, Real b, Real c);

/// The reduced volume v = 6 sqrt(pi) V / A^(3/2) of a closed surface of enclosed volume V and
/// area A: the volume relative to the sphere of the same area (v = 1 for the sphere only, by
/// the isoperimetric inequality). The shape parameter of vesicles.
inline Real reduced_volume(Real volume, Real area) {
  return 6.0 * std::sqrt(std::numbers::pi) * volume /
         (area * std::sqrt(area));
}

/// A spheroid: an ellipsoid with two equal semi-axes, here b = c, symmetric about the x axis.
enum class SpheroidShape {
  prolate,  ///< a >= b = c (elongated along x)
  oblate    ///< a <= b = c (flattened along x)
};

/// The semi-axes (a, b, c), b = c, of the spheroid of the given shape with area 4 pi (the unit
/// sphere's) and reduced volume v in (0, 1]: the aspect ratio a/b is found by bisection on the
/// exact area (the closed forms with asin, prolate, and atanh, oblate), then the axes are scaled
/// to the area. v = 1 gives (1, 1, 1). Throws vesicle::Error for v outside (0, 1] or one too
/// small for an aspect ratio within [1e-6, 1e6].
Vec3 spheroid_semi_axes(Real v, SpheroidShape shape);

}  // namespace vesicle
