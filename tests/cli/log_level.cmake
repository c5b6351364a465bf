# Tests of `--log-level` (label `cli`); included by tests/cli/CMakeLists.txt. None of them
# creates a DDS participant: a bad value is refused while parsing, and the run of
# cli.log_level.applies.* stops at a missing scenario file.
#   cli.log_level.bad.<role>      `mocam <role> ... --log-level bogus`: status 2, stderr names
#                                 the option and the value, nothing created
#   cli.log_level.bad_case        `--log-level INFO`: refused the same way (names are lower case)
#   cli.log_level.applies.<level> `mocam run <missing file> --log-level <level>`: status 2; the
#                                 error line "[mocam run] error: ..." at error, none at off
set(MOCAM_LOG_LEVEL_CHECK ${CMAKE_CURRENT_LIST_DIR}/log_level_check.cmake)
set(MOCAM_LOG_SCENARIO ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper-scenario-1.yaml)

# mocam_log_level_test(NAME CASE ARGS a|b|...)
function(mocam_log_level_test name case args)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DCASE=${case}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} "-DARGS=${args}"
            -P ${MOCAM_LOG_LEVEL_CHECK}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS cli TIMEOUT 30)
endfunction()

mocam_log_level_test(cli.log_level.bad.run bad
  "run|${MOCAM_LOG_SCENARIO}|--out|@WORK@/out|--log-level|bogus")
if(TARGET mocam_dds)
  mocam_log_level_test(cli.log_level.bad.coordinator bad
    "coordinator|${MOCAM_LOG_SCENARIO}|--log-level|bogus")
  mocam_log_level_test(cli.log_level.bad.agent bad "agent|--id|prey|--log-level|bogus")
  mocam_log_level_test(cli.log_level.bad.recorder bad
    "recorder|--out|@WORK@/out|--log-level|bogus")
  mocam_log_level_test(cli.log_level.bad.robot bad "robot|--id|prey|--log-level|bogus")
  mocam_log_level_test(cli.log_level.bad_case bad "agent|--id|prey|--log-level|INFO")
endif()
foreach(level error off)
  mocam_log_level_test(cli.log_level.applies.${level} ${level}
    "run|@WORK@/absent.yaml|--out|@WORK@/out|--log-level|${level}")
endforeach()
