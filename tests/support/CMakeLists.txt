add_library(vesicle_test_support INTERFACE)
target_include_directories(vesicle_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vesicle_test_support INTERFACE vesicle_common GTest::gtest)
target_compile_definitions(vesicle_test_support INTERFACE
  VESICLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
