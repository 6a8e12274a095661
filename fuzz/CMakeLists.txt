# Fuzz targets for the input readers (docs/fuzzing.md); <target>_fuzzer.cpp defines
# LLVMFuzzerTestOneInput.
#  - VESICLE_FUZZ=ON (clang): <target>_fuzzer, a libFuzzer program with ASan and UBSan.
#  - otherwise: <target>_replay (the same source + replay_main.cpp) and the quick test
#    fuzz_replay_<target>, which runs it on corpus/<target>/ and regressions/<target>/.
set(fuzz_targets config_reader gmsh_reader off_reader obj_reader ply_reader)
foreach(target IN LISTS fuzz_targets)
  if(VESICLE_FUZZ)
    set(program ${target}_fuzzer)
    add_executable(${program} ${target}_fuzzer.cpp)
    target_link_options(${program} PRIVATE -fsanitize=fuzzer)
  else()
    set(program ${target}_replay)
    add_executable(${program} ${target}_fuzzer.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${target}
             COMMAND ${program} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS quick TIMEOUT 300)
  endif()
  target_link_libraries(${program} PRIVATE vesicle_io)
  # The real simulation schema lives in cli/, which io may not use; fuzz/ is outside the layers.
  if(target STREQUAL "config_reader")
    target_sources(${program} PRIVATE ${PROJECT_SOURCE_DIR}/src/time/simulation_keys.cpp)
  endif()
endforeach()
