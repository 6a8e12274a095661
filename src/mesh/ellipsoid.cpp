#include "mesh/ellipsoid.hpp"

#include <cmath>

#include "common/error.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {

SurfaceMeshData make_ellipsoid(int level, Real a, Real b, Real c) {
  VESICLE_CHECK(level >= 0, "ellipsoid level must be >= 0, got " << level);
  const Real semi_axes[3] = {a, b, c};
  const char* names[3] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    VESICLE_CHECK(
        std::isfinite(semi_axes[k]) && semi_axes[k] > 0.0,
        "ellipsoid semi-axis " << names[k] << " must be finite and > 0, got " << semi_axes[k]);
  }
  SurfaceMeshData data = make_icosphere(level, 1.0);
  data.nodes.col(0) *= a;
  data.nodes.col(1) *= b;
  data.nodes.col(2) *= c;
  return data;
}

}  // namespace vesicle
