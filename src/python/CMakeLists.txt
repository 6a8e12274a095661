# The Python module `vesicle` (docs/python.md): pybind11 bindings over time/'s SimulationRun,
# built into <build dir>/python/ so PYTHONPATH=<build dir>/python finds it.
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(vesicle_python MODULE
  module.cpp
  mesh_binding.cpp
  simulation_binding.cpp
)
target_link_libraries(vesicle_python PRIVATE vesicle_time)
set_target_properties(vesicle_python PROPERTIES OUTPUT_NAME vesicle
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
install(TARGETS vesicle_python LIBRARY DESTINATION ${VESICLE_PYTHON_INSTALL_DIR})
