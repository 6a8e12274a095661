add_library(vesicle_mesh STATIC
  triangle_mesh.cpp
  icosphere.cpp
  ellipsoid.cpp
  torus.cpp
  mesh_quality.cpp
  surface_folds.cpp
)
target_link_libraries(vesicle_mesh PUBLIC vesicle_common)
