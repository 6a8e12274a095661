add_library(vesicle_geometry STATIC
  exact_surfaces.cpp
  surface_geometry.cpp
  nodal_normals.cpp
  enclosed_volume.cpp
)
target_link_libraries(vesicle_geometry PUBLIC vesicle_fe)
