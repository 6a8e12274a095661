cmake_minimum_required(VERSION 3.25)
project(vesicle VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VESICLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VESICLE_BUILD_TESTS "Build the test suite" ON)
option(VESICLE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VESICLE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; docs/fuzzing.md)" OFF)
option(VESICLE_BUILD_PYTHON "Build the Python module vesicle into <build dir>/python (docs/python.md)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(VESICLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VESICLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VESICLE_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for everything the targets reach, not only the target sources.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
if(VESICLE_BUILD_PYTHON)
  # Debian's /usr/bin/python3 (the one whose numpy, matplotlib and pytest setup.sh installs),
  # not another python3 earlier on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(VESICLE_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
      CACHE STRING "Where `cmake --install` puts the Python module, relative to the prefix")
endif()
# SuiteSparse 5 (Debian 12) ships no CMake or pkg-config files for UMFPACK.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED)
set_target_properties(SuiteSparse::UMFPACK PROPERTIES IMPORTED_LOCATION ${UMFPACK_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${UMFPACK_INCLUDE_DIR})
# MUMPS 5 sequential (Debian libmumps-seq-dev: libdmumps_seq and libsmumps_seq, double and single
# precision, and their fake-MPI companions), no CMake files either.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(MUMPS_DMUMPS_LIBRARY dmumps_seq REQUIRED)
find_library(MUMPS_SMUMPS_LIBRARY smumps_seq REQUIRED)
find_library(MUMPS_COMMON_LIBRARY mumps_common_seq REQUIRED)
find_library(MUMPS_PORD_LIBRARY pord_seq REQUIRED)
find_library(MUMPS_MPISEQ_LIBRARY mpiseq_seq REQUIRED)
add_library(MUMPS::mumps_seq INTERFACE IMPORTED)
set_target_properties(MUMPS::mumps_seq PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${MUMPS_INCLUDE_DIR}
                      INTERFACE_LINK_LIBRARIES "${MUMPS_DMUMPS_LIBRARY};${MUMPS_SMUMPS_LIBRARY};${MUMPS_COMMON_LIBRARY};${MUMPS_PORD_LIBRARY};${MUMPS_MPISEQ_LIBRARY}")

include(GNUInstallDirs)
configure_file(src/common/version.hpp.in ${PROJECT_BINARY_DIR}/generated/common/version.hpp @ONLY)

# One library per folder; each links only the folders below it (STYLE.md layout rule,
# also enforced by tests/layering).
add_subdirectory(src/common)
add_subdirectory(src/mesh)
add_subdirectory(src/fe)
add_subdirectory(src/linalg)
add_subdirectory(src/geometry)
add_subdirectory(src/assembly)
add_subdirectory(src/io)
add_subdirectory(src/models)
add_subdirectory(src/time)
add_subdirectory(src/analysis)
add_subdirectory(src/cli)
if(VESICLE_BUILD_PYTHON)
  # The folder libraries end up in the module's shared object too (the programs and tests keep
  # their usual flags).
  foreach(folder mesh fe linalg geometry assembly config io models time analysis)
    set_target_properties(vesicle_${folder} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endforeach()
  add_subdirectory(src/python)
endif()

# `cmake --install build/release --prefix DIR`: DIR/bin/vesicle, the Python module in
# DIR/${VESICLE_PYTHON_INSTALL_DIR}, and the documentation and examples in DIR/share/doc/vesicle.
install(FILES README.md LICENSE CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

if(VESICLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VESICLE_FUZZ OR VESICLE_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

if(VESICLE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
