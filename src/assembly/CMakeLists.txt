add_library(vesicle_assembly STATIC
  element_coloring.cpp
  system_matrix.cpp
  scalar_forms.cpp
)
# assembly includes geometry, fe, mesh and common only (docs/architecture.md); models brings linalg.
target_link_libraries(vesicle_assembly PUBLIC vesicle_geometry)
