# tests for src/linalg
vesicle_add_test(linalg_test LABEL quick
  SOURCES direct_solver_test.cpp gmres_solver_test.cpp make_linear_solver_test.cpp
          lagged_factorization_solver_test.cpp bordered_matrix_test.cpp bordered_solver_test.cpp
          mumps_solver_test.cpp cholmod_solver_test.cpp
  LIBS vesicle_linalg)
