# Runs `mocam` once on a command line of its own (no scenario) and checks status and output.
#   cmake -DMOCAM=<binary> -DCASE=<case> [-DSUB=<sub-command>] [-DSUBCOMMANDS=a|b|...]
#         -P command_line_check.cmake
# help:    `mocam SUB --help`: status 0 and a line "Usage: .../mocam SUB ..." on stdout
# listed:  `mocam --help`: status 0 and its "Subcommands:" section names exactly SUBCOMMANDS, in
#          that order (a new sub-command without its cli.help.<sub> test fails here)
# unknown: `mocam bogus`: status 2 and "unknown sub-command 'bogus'" on stderr
# none:    `mocam`: status 2 and "a sub-command is required: <SUBCOMMANDS, comma-separated>" on
#          stderr
cmake_minimum_required(VERSION 3.25)

if(NOT MOCAM)
  message(FATAL_ERROR "MOCAM (the path of the mocam binary) is not set")
endif()
string(REPLACE "|" ";" SUBCOMMANDS "${SUBCOMMANDS}")

function(run_mocam)
  execute_process(COMMAND ${MOCAM} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(JOIN " " line mocam ${ARGN})
  set(status "${status}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
  # RESULT_VARIABLE holds the exit status, or a text such as "Segmentation fault" for a signal.
  set(report "${line}\nstatus: '${status}'\nstdout:\n${out}\nstderr:\n${err}" PARENT_SCOPE)
endfunction()

function(expect_in text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${what}'\n${report}")
  endif()
endfunction()

if(CASE STREQUAL "help")
  if(NOT SUB)
    message(FATAL_ERROR "SUB (the sub-command) is not set")
  endif()
  run_mocam(${SUB} --help)
  if(NOT status STREQUAL "0")
    message(FATAL_ERROR "expected exit status 0\n${report}")
  endif()
  if(NOT out MATCHES "(^|\n)Usage: [^\n]*mocam ${SUB}( [^\n]*)?\n")
    message(FATAL_ERROR "expected a line 'Usage: ...mocam ${SUB} ...' on stdout\n${report}")
  endif()
elseif(CASE STREQUAL "listed")
  run_mocam(--help)
  if(NOT status STREQUAL "0")
    message(FATAL_ERROR "expected exit status 0\n${report}")
  endif()
  string(FIND "${out}" "\nSubcommands:\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "no 'Subcommands:' section on stdout\n${report}")
  endif()
  string(SUBSTRING "${out}" ${at} -1 section)
  string(REGEX MATCHALL "\n  [a-z][a-z0-9-]*" names "${section}")
  list(TRANSFORM names STRIP)
  if(NOT names STREQUAL SUBCOMMANDS)
    message(FATAL_ERROR "mocam --help lists '${names}', the tests cover '${SUBCOMMANDS}'\n"
                        "(register a cli.help.<sub> test for every sub-command)\n${report}")
  endif()
elseif(CASE STREQUAL "unknown")
  run_mocam(bogus)
  if(NOT status STREQUAL "2")
    message(FATAL_ERROR "expected exit status 2\n${report}")
  endif()
  expect_in("${err}" "mocam: error: unknown sub-command 'bogus'")
  expect_in("${err}" "--help")
elseif(CASE STREQUAL "none")
  run_mocam()
  if(NOT status STREQUAL "2")
    message(FATAL_ERROR "expected exit status 2\n${report}")
  endif()
  string(JOIN ", " listed ${SUBCOMMANDS})
  expect_in("${err}" "mocam: error: a sub-command is required: ${listed}")
else()
  message(FATAL_ERROR "CASE must be help, listed, unknown or none, not '${CASE}'")
endif()
