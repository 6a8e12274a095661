# tests for src/mesh
vesicle_add_test(mesh_test LABEL quick
  SOURCES
    triangle_mesh_test.cpp
    icosphere_test.cpp
    ellipsoid_test.cpp
    torus_test.cpp
    mesh_quality_test.cpp
    newest_vertex_bisection_test.cpp
    edge_swap_test.cpp
    exact_surface_test.cpp
  LIBS vesicle_mesh GTest::gmock)
