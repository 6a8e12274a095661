# Runs one command and checks its exit status and output: the body of every tests/cli test.
#
#   cmake -DEXIT=<code|nonzero> [-DSTDOUT_FILE=path] [-DONE_LINE_STDERR=ON]
#         [-DN_STDOUT=n -DSTDOUT_0=regex ...] [-DN_STDERR=n -DSTDERR_0=regex ...]
#         -P run_cli.cmake -- <program> <args...>
#
# EXIT: the expected exit status (default 0), or `nonzero` for any failure exit (a crash by a
# signal is never accepted). STDOUT_i / STDERR_i: regular expressions (CMake syntax) that must
# each match somewhere in standard output / standard error. ONE_LINE_STDERR: standard error is
# exactly one line. STDOUT_FILE: standard output is also written to this file (for a later test).
cmake_minimum_required(VERSION 3.25)

set(command)
set(in_command OFF)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE 0 ${last})
  if(in_command)
    list(APPEND command "${CMAKE_ARGV${i}}")
  elseif("${CMAKE_ARGV${i}}" STREQUAL "--")
    set(in_command ON)
  endif()
endforeach()
if(NOT command)
  message(FATAL_ERROR "run_cli.cmake: no command after --")
endif()
if(NOT DEFINED EXIT)
  set(EXIT 0)
endif()

execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
string(JOIN " " shown ${command})
message(STATUS "command: ${shown}\n-- exit status: ${status}\n-- stdout:\n${out}\n-- stderr:\n${err}")
if(DEFINED STDOUT_FILE)
  file(WRITE "${STDOUT_FILE}" "${out}")
endif()

set(failures)
if(NOT status MATCHES "^[0-9]+$")
  list(APPEND failures "did not exit normally: ${status}")
elseif(EXIT STREQUAL "nonzero")
  if(status EQUAL 0)
    list(APPEND failures "exit status 0, expected a failure")
  endif()
elseif(NOT status EQUAL EXIT)
  list(APPEND failures "exit status ${status}, expected ${EXIT}")
endif()
foreach(stream STDOUT STDERR)
  if(stream STREQUAL "STDOUT")
    set(text "${out}")
  else()
    set(text "${err}")
  endif()
  if(DEFINED N_${stream} AND N_${stream} GREATER 0)
    math(EXPR last "${N_${stream}} - 1")
    foreach(i RANGE 0 ${last})
      if(NOT text MATCHES "${${stream}_${i}}")
        list(APPEND failures "${stream} does not match '${${stream}_${i}}'")
      endif()
    endforeach()
  endif()
endforeach()
if(ONE_LINE_STDERR AND NOT err MATCHES "^[^\n]+\n$")
  list(APPEND failures "stderr is not exactly one line")
endif()

if(failures)
  string(JOIN "\n  " failures ${failures})
  message(FATAL_ERROR "FAILED:\n  ${failures}")
endif()
