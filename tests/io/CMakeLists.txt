# tests for src/io
vesicle_add_test(io_mesh_reader_test LABEL quick
  SOURCES
    line_reader_test.cpp
    mesh_reader_test.cpp
    mesh_reader_errors_test.cpp
  LIBS vesicle_io GTest::gmock)
vesicle_add_test(io_config_test LABEL quick SOURCES config/suggestion_test.cpp config/config_schema_test.cpp config/config_reader_test.cpp config/config_writer_test.cpp config/config_reference_test.cpp config/simulation_key_ranges_test.cpp ${PROJECT_SOURCE_DIR}/src/time/simulation_keys.cpp LIBS vesicle_io)
# output writers (VTU, PVD, CSV, atomic files)
vesicle_add_test(io_output_test LABEL quick SOURCES vtk_writer_test.cpp csv_writer_test.cpp record_file_test.cpp LIBS vesicle_io)
# The real VTK library (Debian package python3-vtk9) reads a sample written at test time.
add_executable(write_sample_vtu write_sample_vtu.cpp)
target_link_libraries(write_sample_vtu PRIVATE vesicle_io)
add_test(NAME io_write_sample_vtu COMMAND write_sample_vtu ${CMAKE_CURRENT_BINARY_DIR}/sample_vtu)
add_test(NAME io_check_vtu_with_vtk
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vtu.py
                 ${CMAKE_CURRENT_BINARY_DIR}/sample_vtu/sample_1.vtu 320 phi u triangle_index
                 --sphere-radius 1.5 --pvd ${CMAKE_CURRENT_BINARY_DIR}/sample_vtu/sample.pvd
                 --pvd-entries 2)
set_tests_properties(io_write_sample_vtu PROPERTIES LABELS quick FIXTURES_SETUP io_sample_vtu)
set_tests_properties(io_check_vtu_with_vtk PROPERTIES LABELS quick FIXTURES_REQUIRED io_sample_vtu)
