# Google Benchmark programs (Debian libbenchmark-dev), one per hot path; see docs/benchmarks.md.
find_package(benchmark REQUIRED)

# KLU and METIS are compared in flow_system_benchmark only (the library does not use them).
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h)
find_library(METIS_LIBRARY metis)

# Direct factorization of the flow and Cahn-Hilliard step systems, levels 2 to 4.
add_executable(flow_system_benchmark flow_system_benchmark.cpp)
target_include_directories(flow_system_benchmark PRIVATE ${KLU_INCLUDE_DIR})
target_link_libraries(flow_system_benchmark PRIVATE vesicle_models MUMPS::mumps_seq
                      SuiteSparse::UMFPACK ${KLU_LIBRARY} benchmark::benchmark)
if(METIS_INCLUDE_DIR AND METIS_LIBRARY)
  target_include_directories(flow_system_benchmark PRIVATE ${METIS_INCLUDE_DIR})
  target_link_libraries(flow_system_benchmark PRIVATE ${METIS_LIBRARY})
  target_compile_definitions(flow_system_benchmark PRIVATE VESICLE_BENCHMARK_HAVE_METIS)
endif()

# The kernels of one time step (geometry update, each assembly, each solve fresh and lagged).
add_executable(step_kernels_benchmark step_kernels_benchmark.cpp)
target_link_libraries(step_kernels_benchmark PRIVATE vesicle_models benchmark::benchmark)
