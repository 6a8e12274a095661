#pragma once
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

}  // namespace vesicle
