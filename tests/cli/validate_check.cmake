# Runs `mocam validate` once and checks its exit status and output.
#   cmake -DMOCAM=<binary> -DEXPECT=bad|good|help|no_argument [-DFILE=<scenario>]
#         [-DEXPECTED=<substring>] [-DFLEET=<fleet file>] -P validate_check.cmake
# bad:  status exactly 2 (a signal or any other status fails), stderr contains EXPECTED, or else
#       the text after "# expect: " on the file's first line; no "internal error".
# good: status 0, stdout is one line "<name>: ...: valid" where <name> is the file's stem.
cmake_minimum_required(VERSION 3.25)

if(NOT MOCAM)
  message(FATAL_ERROR "MOCAM (the path of the mocam binary) is not set")
endif()

if(EXPECT STREQUAL "help")
  execute_process(COMMAND ${MOCAM} validate --help RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status STREQUAL "0" OR NOT out MATCHES "file")
    message(FATAL_ERROR "mocam validate --help: status '${status}'\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  return()
endif()

if(EXPECT STREQUAL "no_argument")
  execute_process(COMMAND ${MOCAM} validate RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status STREQUAL "2")
    message(FATAL_ERROR "mocam validate (no file): status '${status}', expected 2\n${err}")
  endif()
  return()
endif()

set(args)
if(FLEET)
  set(args --fleet ${FLEET})
endif()
execute_process(COMMAND ${MOCAM} validate ${FILE} ${args} RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
# RESULT_VARIABLE holds the exit status, or a text such as "Segmentation fault" for a signal.
set(report "mocam validate ${FILE} ${args}\nstatus: '${status}'\nstdout:\n${out}\nstderr:\n${err}")

if(EXPECT STREQUAL "bad")
  if(NOT DEFINED EXPECTED)
    # The first line only; the rest may be anything, even binary garbage.
    file(STRINGS ${FILE} first LIMIT_COUNT 1 REGEX "^# expect: ")
    if(NOT first)
      message(FATAL_ERROR "${FILE}: the first line must be '# expect: <substring>'")
    endif()
    string(REGEX REPLACE "^# expect: " "" EXPECTED "${first}")
    string(REPLACE "\\;" ";" EXPECTED "${EXPECTED}")  # file(STRINGS) escapes ';' as a list
  endif()
  if(NOT status STREQUAL "2")
    message(FATAL_ERROR "expected exit status 2\n${report}")
  endif()
  string(FIND "${err}" "${EXPECTED}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr does not contain '${EXPECTED}'\n${report}")
  endif()
  if(err MATCHES "internal error")
    message(FATAL_ERROR "an internal error is a bug, not a rejected input\n${report}")
  endif()
elseif(EXPECT STREQUAL "good")
  get_filename_component(stem ${FILE} NAME_WE)
  if(NOT status STREQUAL "0")
    message(FATAL_ERROR "expected exit status 0\n${report}")
  endif()
  if(NOT out MATCHES "^${stem}: [^\n]*: valid\n$")
    message(FATAL_ERROR "expected one line '${stem}: ...: valid' on stdout\n${report}")
  endif()
else()
  message(FATAL_ERROR "EXPECT must be bad, good, help or no_argument, not '${EXPECT}'")
endif()
