# Tests that run the real `mocam` binary on scenario files (label `cli`).
#   cli.validate.bad.<stem>   every tests/scenarios/bad/*.yaml: exit status 2, the expected
#                             substring (its first line "# expect: ...") on stderr, no crash
#   cli.validate.good.<stem>  every deploy/scenarios/*.yaml: exit status 0, "<name>: ...: valid"
#   cli.validate.fleet.bad.<stem>   every tests/fleets/bad/*.yaml with `--fleet`: exit status 2
#                             and exactly the message its first line gives
#   cli.validate.fleet.good.<stem>  every deploy/fleets/*.yaml with its scenario: status 0 and the
#                             fleet's summary
#   cli.help.<sub>            `mocam <sub> --help` for every sub-command: status 0, a usage line
#   cli.help.listed           `mocam --help` lists exactly the sub-commands tested above
#   cli.unknown_subcommand    `mocam bogus`: status 2, "unknown sub-command 'bogus'"
#   cli.no_subcommand         `mocam`: status 2, "a sub-command is required: <list>"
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

set(MOCAM_VALIDATE_FLEET_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/validate_fleet_check.cmake)
file(GLOB MOCAM_BAD_FLEETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fleets/bad/*.yaml)
foreach(file ${MOCAM_BAD_FLEETS})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME cli.validate.fleet.bad.${stem}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DFLEET=tests/fleets/bad/${stem}.yaml
            -DSCENARIO=tests/fleets/scenarios/realtime-mixed.yaml -DEXPECT=bad
            -P ${MOCAM_VALIDATE_FLEET_CHECK}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.validate.fleet.bad.${stem} PROPERTIES LABELS cli TIMEOUT 30)
endforeach()
file(GLOB MOCAM_DEPLOY_FLEETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/fleets/*.yaml)
foreach(file ${MOCAM_DEPLOY_FLEETS})
  get_filename_component(name ${file} NAME)
  string(REGEX REPLACE "\\.fleet\\.yaml$" "" stem ${name})
  add_test(NAME cli.validate.fleet.good.${stem}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DFLEET=deploy/fleets/${name}
            -DEXPECT=good -P ${MOCAM_VALIDATE_FLEET_CHECK}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.validate.fleet.good.${stem} PROPERTIES LABELS cli TIMEOUT 30)
endforeach()
# A fleet file that does not exist: status 2 and a message naming it.
add_test(NAME cli.validate.fleet.missing_file
  COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam>
          -DFILE=deploy/scenarios/paper-scenario-1.yaml
          -DFLEET=tests/fleets/does-not-exist.yaml -DEXPECT=bad
          "-DEXPECTED=tests/fleets/does-not-exist.yaml: cannot open the fleet file"
          -P ${MOCAM_VALIDATE_CHECK}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.validate.fleet.missing_file PROPERTIES LABELS cli TIMEOUT 30)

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

# Every sub-command, in `mocam --help` order (CommandSpec::order); the DDS services exist only
# when their library is built (the same condition as in services/CMakeLists.txt). A new
# sub-command belongs here too: cli.help.listed fails until it is.
set(MOCAM_SUBCOMMANDS validate fleet simulate plot bag run)
if(TARGET mocam_dds)
  list(APPEND MOCAM_SUBCOMMANDS coordinator agent recorder robot record summary replay)
endif()
set(MOCAM_COMMAND_LINE_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/command_line_check.cmake)
string(JOIN "|" subcommands ${MOCAM_SUBCOMMANDS})
foreach(sub ${MOCAM_SUBCOMMANDS})
  add_test(NAME cli.help.${sub}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DCASE=help -DSUB=${sub}
            -P ${MOCAM_COMMAND_LINE_CHECK})
  set_tests_properties(cli.help.${sub} PROPERTIES LABELS cli TIMEOUT 30)
endforeach()
foreach(case listed unknown none)
  set(name cli.help.listed)
  if(case STREQUAL "unknown")
    set(name cli.unknown_subcommand)
  elseif(case STREQUAL "none")
    set(name cli.no_subcommand)
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DCASE=${case}
            "-DSUBCOMMANDS=${subcommands}" -P ${MOCAM_COMMAND_LINE_CHECK})
  set_tests_properties(${name} PROPERTIES LABELS cli TIMEOUT 30)
endforeach()

# `mocam bag info` on a rosbag2 fixture, on a path that does not exist and on a directory that
# is not a bag (tests/cli/bag_info_check.cmake).
foreach(case fixture missing not_a_bag)
  add_test(NAME cli.bag.info.${case}
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam> -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/bag_info_check.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.bag.info.${case} PROPERTIES LABELS cli TIMEOUT 30 ENVIRONMENT TZ=UTC)
endforeach()

# simulate / plot command-line tests (trace, summary, figures, exit statuses).
include(${CMAKE_CURRENT_SOURCE_DIR}/simulate.cmake)

# --log-level of every role: refused values, and the level applied.
include(${CMAKE_CURRENT_SOURCE_DIR}/log_level.cmake)

# `mocam run` refuses what the coordinator would refuse, before it starts any process
# (tests/cli/run_refusal.sh): exit 2, the coordinator's message, no output directory, no fork.
foreach(case dopri5_lockstep dopri5_scenario_mode)
  add_test(NAME cli.run.refused.${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_refusal.sh $<TARGET_FILE:mocam>
            ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper-scenario-1.yaml ${case}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.run.refused.${case} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()
# A shadower at infinity (docs/MATH.md G) runs in `mocam simulate` only.
add_test(NAME cli.run.refused.at_infinity
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_refusal.sh $<TARGET_FILE:mocam>
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/bat-and-hunter-one-moth.yaml at_infinity
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run.refused.at_infinity PROPERTIES LABELS cli TIMEOUT 60)

# `mocam run --fleet` refuses a fleet that does not fit the run, before it starts any process
# (tests/cli/run_fleet_refusal.sh): exit 2, the message, no output directory, no fork.
foreach(case lockstep_scenario scenario_time_scale time_scale_option mode_option bad_fleet
             simulate_without_fleet)
  add_test(NAME cli.run.fleet_refused.${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fleet_refusal.sh $<TARGET_FILE:mocam> ${case}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.run.fleet_refused.${case} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# `mocam summary BAG` / `mocam plot BAG` on a bag that is not a mocam run's (a rosbag2 fixture)
# and on a missing path: status 2, the reason on stderr.
if(TARGET mocam_dds)
  add_test(NAME cli.bag_rebuild_refusals
    COMMAND ${CMAKE_COMMAND} -DMOCAM=$<TARGET_FILE:mocam>
            -DBAG=${PROJECT_SOURCE_DIR}/tests/data/rosbag2/talker
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bag_rebuild_refusals
            -P ${CMAKE_CURRENT_SOURCE_DIR}/bag_rebuild_check.cmake)
  set_tests_properties(cli.bag_rebuild_refusals PROPERTIES LABELS cli TIMEOUT 30)
endif()

# A bad --team or MOCAM_TEAM (docs/DDS.md, "Teams"): exit 2 and the rule, from `mocam run` before
# it starts anything and from a role before it joins DDS (tests/cli/team_refusal.sh).
add_test(NAME cli.team_refused
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/team_refusal.sh $<TARGET_FILE:mocam>
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper-scenario-1.yaml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.team_refused PROPERTIES LABELS cli TIMEOUT 60)
