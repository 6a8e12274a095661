# The Python module's tests (pytest from Debian's python3-pytest), one ctest test per file,
# label quick. They import the module from <build dir>/python and run the built program.
set(python_test_environment
    PYTHONPATH=${PROJECT_BINARY_DIR}/python
    VESICLE_PROGRAM=$<TARGET_FILE:vesicle>
    VESICLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    OMP_NUM_THREADS=1)
foreach(file test_configuration test_simulation test_mesh test_same_as_cli)
  add_test(NAME python_${file}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${file} PROPERTIES LABELS quick
                       ENVIRONMENT "${python_test_environment}")
endforeach()

# The worked examples of examples/python, each as a user runs it (small settings).
foreach(example 01_default_run_energies 02_mesh_from_arrays 03_parameter_scan)
  add_test(NAME python_example_${example}
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${example}.py
                   --output ${CMAKE_CURRENT_BINARY_DIR}/examples/${example} --small
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_example_${example} PROPERTIES LABELS quick
                       ENVIRONMENT "${python_test_environment}")
endforeach()
