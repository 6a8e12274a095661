# Canaries of the sanitizer build: programs with one known error each, whose sanitizer report
# the test expects. They show that the debug-quick run (.ci/run) catches such errors, so its
# passing means something. Built only with VESICLE_SANITIZE.
set(report_heap_overflow "AddressSanitizer: heap-buffer-overflow")
set(report_use_after_free "AddressSanitizer: heap-use-after-free")
set(report_signed_overflow "runtime error: signed integer overflow")
set(report_leak "LeakSanitizer: detected memory leaks")
foreach(error heap_overflow use_after_free signed_overflow leak)
  add_executable(sanitizer_canary_${error} canary.cpp)
  target_compile_definitions(sanitizer_canary_${error} PRIVATE CANARY_${error})
  add_test(NAME sanitizer_canary_${error} COMMAND sanitizer_canary_${error})
  set_tests_properties(sanitizer_canary_${error} PROPERTIES LABELS quick
                       PASS_REGULAR_EXPRESSION "${report_${error}}")
endforeach()
