# src/linalg: linear solvers behind LinearSolver (direct: UMFPACK, MUMPS, Eigen SparseLU,
# CHOLMOD Cholesky; Krylov: GMRES).
add_library(vesicle_linalg STATIC
  linear_solver.cpp
  direct_solver.cpp
  umfpack_solver.cpp
  mumps_solver.cpp
  cholmod_solver.cpp
  sparse_lu_solver.cpp
  gmres_solver.cpp
  lagged_factorization_solver.cpp
  bordered_matrix.cpp
  bordered_solver.cpp
  make_linear_solver.cpp
)
# CHOLMOD: SuiteSparse 5 has no CMake files either; its header sits beside umfpack.h.
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_link_libraries(vesicle_linalg PUBLIC vesicle_common SuiteSparse::UMFPACK
                      MUMPS::mumps_seq ${CHOLMOD_LIBRARY})
