add_library(vesicle_assembly STATIC
  element_coloring.cpp
  system_matrix.cpp
  scalar_forms.cpp
)
target_link_libraries(vesicle_assembly PUBLIC vesicle_geometry vesicle_linalg)
