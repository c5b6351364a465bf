# Runs `mocam validate SCENARIO --fleet FLEET` once and checks its exit status and output.
#   cmake -DMOCAM=<binary> -DEXPECT=bad|good -DFLEET=<fleet file> [-DSCENARIO=<scenario>]
#         -P validate_fleet_check.cmake
# Paths are relative to the working directory (the repository root), as a user types them. The
# scenario is the one the fleet file names on a "# scenario: " line, else SCENARIO.
# bad:  status exactly 2 and stderr exactly "mocam: error: FLEET" + the text after "# expect: "
#       on the file's first line (its SCENARIO standing for the scenario's path); no crash.
# good: status 0; stdout the scenario's "<stem>: ...: valid" line, then "fleet FLEET: ..." and one
#       line per robot of the scenario, every ros2 robot's with its command and pose topics.
cmake_minimum_required(VERSION 3.25)

foreach(var MOCAM EXPECT FLEET)
  if(NOT ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()

file(STRINGS ${FLEET} named REGEX "^# scenario: " LIMIT_COUNT 1)
if(named)
  string(REGEX REPLACE "^# scenario: " "" SCENARIO "${named}")
endif()
if(NOT SCENARIO)
  message(FATAL_ERROR "${FLEET} names no scenario and SCENARIO is not set")
endif()

execute_process(COMMAND ${MOCAM} validate ${SCENARIO} --fleet ${FLEET} RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(report "mocam validate ${SCENARIO} --fleet ${FLEET}\nstatus: '${status}'\nstdout:\n${out}\nstderr:\n${err}")

if(EXPECT STREQUAL "bad")
  file(STRINGS ${FLEET} first LIMIT_COUNT 1 REGEX "^# expect: " ENCODING UTF-8)
  if(NOT first)
    message(FATAL_ERROR "${FLEET}: the first line must be '# expect: <message>'")
  endif()
  string(REGEX REPLACE "^# expect: " "" expected "${first}")
  string(REPLACE "\\;" ";" expected "${expected}")  # file(STRINGS) escapes ';' as a list
  string(REPLACE "SCENARIO" "${SCENARIO}" expected "${expected}")
  if(NOT status STREQUAL "2")
    message(FATAL_ERROR "expected exit status 2\n${report}")
  endif()
  if(NOT err STREQUAL "mocam: error: ${FLEET}${expected}\n")
    message(FATAL_ERROR "expected stderr 'mocam: error: ${FLEET}${expected}'\n${report}")
  endif()
elseif(EXPECT STREQUAL "good")
  get_filename_component(stem ${SCENARIO} NAME_WE)
  if(NOT status STREQUAL "0")
    message(FATAL_ERROR "expected exit status 0\n${report}")
  endif()
  if(NOT out MATCHES "^${stem}: [^\n]*: valid\nfleet ${FLEET}: [0-9]+ ros2, [0-9]+ observed, [0-9]+ sim\n")
    message(FATAL_ERROR "expected the scenario's line, then the fleet's\n${report}")
  endif()
  execute_process(COMMAND ${MOCAM} validate ${SCENARIO} --robots OUTPUT_VARIABLE ids)
  string(REGEX MATCHALL "[^\n]+" ids "${ids}")
  foreach(id ${ids})
    if(NOT out MATCHES "\n  ${id}: (sim|ros2|observed)")
      message(FATAL_ERROR "no line for robot ${id}\n${report}")
    endif()
  endforeach()
  # '; ' separates the parts of a robot's line, and ';' separates a CMake list.
  string(REPLACE ";" "," flat "${out}")
  string(REGEX MATCHALL "\n  [A-Za-z0-9_]+: ros2[^\n]*" ros2_lines "${flat}")
  if(NOT ros2_lines)
    message(FATAL_ERROR "a deployed fleet has a ros2 robot\n${report}")
  endif()
  foreach(line ${ros2_lines})
    if(NOT line MATCHES ", command [a-z_]+/msg/[A-Za-z]+ (body|world)[^,]* on /[^,]*, pose [a-z_]+/msg/[A-Za-z]+ frame_id [^ ]+ on /")
      message(FATAL_ERROR "ros2 robot line without its interfaces: '${line}'\n${report}")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "EXPECT must be bad or good, not '${EXPECT}'")
endif()
