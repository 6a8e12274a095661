# The Slurm array job script of `vesicle sweep --scheduler slurm`, a library of its own for its
# unit tests (tests/cli/slurm_script_test.cpp).
add_library(vesicle_slurm_script STATIC slurm_script.cpp)
target_link_libraries(vesicle_slurm_script PUBLIC vesicle_common)

add_executable(vesicle
  main.cpp
  bench_command.cpp
  run_command.cpp
  verify_command.cpp
  mesh_command.cpp
  config_command.cpp
  plot_command.cpp
  render_command.cpp
  sweep_command.cpp
  sweep_plan.cpp
  sweep_tables.cpp
  child_process.cpp
  convergence_command.cpp
  critical_times_command.cpp
)
target_link_libraries(vesicle PRIVATE vesicle_slurm_script vesicle_analysis vesicle_time vesicle_models vesicle_io CLI11::CLI11 nlohmann_json::nlohmann_json)
# plot, render and critical-times run the Python scripts of tools/python: installed beside the
# program (PREFIX/share/vesicle/python), else those of the source tree.
set(installed_python_dir ${CMAKE_INSTALL_DATADIR}/vesicle/python)
target_compile_definitions(vesicle PRIVATE VESICLE_PYTHON_DIR="${PROJECT_SOURCE_DIR}/tools/python"
                           VESICLE_INSTALLED_PYTHON_DIR="${installed_python_dir}")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/python/ DESTINATION ${installed_python_dir}
        FILES_MATCHING PATTERN "*.py")
install(TARGETS vesicle RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
