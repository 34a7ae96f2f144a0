# Runs the command given after "--" and judges it by both its exit code and
# its output, so that neither can hide the other (a pass regular expression
# alone makes CTest ignore the exit code):
#   cmake -DEXPECT=<regex> [-DEXPECT_FAILURE=ON] [-DREJECT=<regex>] -P RunChecked.cmake -- <command> [args...]
# Passes when the command exits 0 and its output (stdout and stderr) matches
# EXPECT; with EXPECT_FAILURE, when it exits non-zero and its output matches
# EXPECT (a negative control: the failure must be the one expected, not any).
# With REJECT, output matching it fails the test whatever the exit code (an
# error printed by another MPI rank does not change the exit code).
set(command)
set(after_separator OFF)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach (i RANGE 1 ${last})
  if (after_separator)
    list(APPEND command "${CMAKE_ARGV${i}}")
  elseif ("${CMAKE_ARGV${i}}" STREQUAL "--")
    set(after_separator ON)
  endif ()
endforeach ()
if (NOT command OR NOT DEFINED EXPECT)
  message(FATAL_ERROR "usage: cmake -DEXPECT=<regex> [-DEXPECT_FAILURE=ON] -P RunChecked.cmake -- <command>")
endif ()

execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
message("${output}")
if (DEFINED REJECT AND NOT REJECT STREQUAL "" AND output MATCHES "${REJECT}")
  message(FATAL_ERROR "the output matches '${REJECT}', which it must not")
endif ()
if (NOT output MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match '${EXPECT}' (exit code ${rc})")
endif ()
if (NOT rc MATCHES "^[0-9]+$")
  # A signal, not an exit code: a crash is never the failure a test expects.
  message(FATAL_ERROR "the command did not exit normally: ${rc}")
elseif (EXPECT_FAILURE AND rc EQUAL 0)
  message(FATAL_ERROR "expected a failure, but the command exited 0")
elseif (NOT EXPECT_FAILURE AND NOT rc EQUAL 0)
  message(FATAL_ERROR "the command failed with exit code ${rc}")
endif ()
