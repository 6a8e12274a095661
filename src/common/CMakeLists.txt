add_library(vesicle_common INTERFACE)
target_include_directories(vesicle_common INTERFACE ${PROJECT_SOURCE_DIR}/src
                                                    ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(vesicle_common INTERFACE Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)
target_compile_features(vesicle_common INTERFACE cxx_std_20)
