add_library(vesicle_fe STATIC
  lagrange.cpp
  block_layout.cpp
  quadrature.cpp
  triangle_quadrature_tables.cpp
  reference_tables.cpp
  field_transfer.cpp
)
target_link_libraries(vesicle_fe PUBLIC vesicle_mesh)
