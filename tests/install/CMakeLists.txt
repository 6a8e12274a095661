# `cmake --install` into a temporary prefix, then the installed program and module run there.
add_test(NAME install_and_run
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_install.py
                 ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${VESICLE_PYTHON_INSTALL_DIR})
set_tests_properties(install_and_run PROPERTIES LABELS quick ENVIRONMENT OMP_NUM_THREADS=1)
