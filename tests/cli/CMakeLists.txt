# Tests that run the real `mocam` binary on scenario files (label `cli`).
#   cli.validate.bad.<stem>   every tests/scenarios/bad/*.yaml: exit status 2, the expected
#                             substring (its first line "# expect: ...") on stderr, no crash
#   cli.validate.good.<stem>  every deploy/scenarios/*.yaml: exit status 0, "<name>: ...: valid"
set(MOCAM_VALIDATE_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/validate_check.cmake)

file(GLOB MOCAM_BAD_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/scenarios/bad/*.yaml)
foreach(file ${MOCAM_BAD_SCENARIOS})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME cli.validate.bad.${stem}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DFILE=${file} -DEXPECT=bad
            -P ${MOCAM_VALIDATE_CHECK}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.validate.bad.${stem} PROPERTIES LABELS cli TIMEOUT 30)
endforeach()

file(GLOB MOCAM_GOOD_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/scenarios/*.yaml)
foreach(file ${MOCAM_GOOD_SCENARIOS})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME cli.validate.good.${stem}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DFILE=${file} -DEXPECT=good
            -P ${MOCAM_VALIDATE_CHECK}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.validate.good.${stem} PROPERTIES LABELS cli TIMEOUT 30)
endforeach()

# A file that does not exist: status 2 and a message naming it.
add_test(NAME cli.validate.missing_file
  COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam>
          -DFILE=${PROJECT_SOURCE_DIR}/tests/scenarios/does-not-exist.yaml -DEXPECT=bad
          "-DEXPECTED=does-not-exist.yaml: cannot open the scenario file"
          -P ${MOCAM_VALIDATE_CHECK}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# `mocam validate --help` exits 0 and documents the file argument.
add_test(NAME cli.validate.help
  COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DEXPECT=help -P ${MOCAM_VALIDATE_CHECK})
# `mocam validate` without a file is a bad command line: status 2.
add_test(NAME cli.validate.no_argument
  COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DEXPECT=no_argument
          -P ${MOCAM_VALIDATE_CHECK})
set_tests_properties(cli.validate.missing_file cli.validate.help cli.validate.no_argument
  PROPERTIES LABELS cli TIMEOUT 30)

# simulate / plot command-line tests (trace, summary, figures, exit statuses).
include(${CMAKE_CURRENT_SOURCE_DIR}/simulate.cmake)
