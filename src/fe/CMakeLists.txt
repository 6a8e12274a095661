add_library(vesicle_fe STATIC
  lagrange.cpp
  block_layout.cpp
)
target_link_libraries(vesicle_fe PUBLIC vesicle_mesh)
