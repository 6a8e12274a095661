add_library(vesicle_geometry STATIC
  surface_geometry.cpp
)
target_link_libraries(vesicle_geometry PUBLIC vesicle_fe)
