# tests for src/fe
vesicle_add_test(fe_test LABEL quick
  SOURCES
    quadrature_test.cpp
    lagrange_test.cpp
    block_layout_test.cpp
  LIBS vesicle_fe)
