add_library(vesicle_mesh STATIC
  triangle_mesh.cpp
  icosphere.cpp
  ellipsoid.cpp
  torus.cpp
  exact_surface.cpp
  mesh_quality.cpp
  surface_folds.cpp
  newest_vertex_bisection.cpp
  edge_swap.cpp
  refinement_edges.cpp
)
target_link_libraries(vesicle_mesh PUBLIC vesicle_common)
