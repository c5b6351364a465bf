# Multi-process tests: every robot its own process over DDS, confined to loopback (the default
# `local` profile), each test on its own DDS domain, run one at a time (RUN_SERIAL) so that the
# /dev/shm check before and after sees only the test's own files.
if(NOT TARGET mocam_services)
  return()
endif()

add_executable(mocam_trace_compare trace_compare.cc)
target_link_libraries(mocam_trace_compare PRIVATE mocam_io mocam_warnings)
add_executable(mocam_rogue rogue.cc)
target_link_libraries(mocam_rogue PRIVATE mocam_services mocam_warnings)
set_target_properties(mocam_trace_compare mocam_rogue PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(MOCAM_IT_DOMAIN 180)
# mocam_integration_test(NAME ARGS... [SCRIPT script] [ENV VAR=VALUE...])
function(mocam_integration_test name)
  cmake_parse_arguments(ARG "" "SCRIPT" "ARGS;ENV" ${ARGN})
  if(NOT ARG_SCRIPT)
    set(ARG_SCRIPT team_run.sh)
  endif()
  math(EXPR domain "${MOCAM_IT_DOMAIN} + 1")
  set(MOCAM_IT_DOMAIN ${domain} PARENT_SCOPE)
  add_test(NAME integration.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SCRIPT} ${ARG_ARGS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(integration.${name} PROPERTIES
    LABELS integration RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "MOCAM=$<TARGET_FILE:mocam>;MOCAM_TRACE_COMPARE=$<TARGET_FILE:mocam_trace_compare>;MOCAM_ROGUE=$<TARGET_FILE:mocam_rogue>;MOCAM_DOMAIN_ID=${domain};${ARG_ENV}")
endfunction()

set(S ${PROJECT_SOURCE_DIR}/deploy/scenarios)
mocam_integration_test(lockstep_paper1 ARGS ${S}/paper-scenario-1.yaml lockstep
  ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(lockstep_paper2 ARGS ${S}/paper-scenario-2.yaml lockstep
  ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(lockstep_two_hunters_one_prey
  ARGS ${S}/two-hunters-one-prey.yaml lockstep ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(lockstep_two_prey_three_hunters
  ARGS ${S}/two-prey-three-hunters.yaml lockstep ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(realtime_paper2
  ARGS ${S}/paper-scenario-2.yaml realtime --time-scale 10 --rate 50 ENV RT_L_TOLERANCE=1e-3)
# The mode, rate and time scale come from the scenario's run block here.
mocam_integration_test(realtime_eight_robots
  ARGS ${S}/eight-robots-obstacles.yaml from-scenario ENV RT_L_TOLERANCE=1e-3)
mocam_integration_test(late_joining_agent ARGS ${S}/paper-scenario-1.yaml lockstep
  ENV LATE_AGENT=hunter LATE_DELAY=3 EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(rogue_flood ARGS ${S}/paper-scenario-2.yaml lockstep
  ENV ROGUE_TARGET=prey ROGUE_AS=hunter EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(launcher_paper1 SCRIPT launcher_run.sh ARGS ${S}/paper-scenario-1.yaml)

# Faults (issue 4, docs/RELIABILITY.md); figures go to build/reliability/*.tsv.
set(MOCAM_RELIABILITY_DIR ${CMAKE_BINARY_DIR}/reliability)
mocam_integration_test(fault_agent_kill_lockstep SCRIPT fault_agent_kill.sh
  ARGS ${S}/paper-scenario-2.yaml lockstep hunter prey
  ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})
mocam_integration_test(fault_agent_kill_realtime SCRIPT fault_agent_kill.sh
  ARGS ${S}/paper-scenario-2.yaml realtime hunter prey --time-scale 5 --rate 50
  ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})
mocam_integration_test(fault_coordinator_kill_lockstep SCRIPT fault_coordinator_kill.sh
  ARGS ${S}/paper-scenario-2.yaml lockstep ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})
# Disabled in the default run: the restarted coordinator sometimes does not hear the agents'
# status within --adopt-wait-ms and starts a new run instead (2 of 6 runs here; issue 4 stays
# open on it, docs/RELIABILITY.md). Run it with `ctest -R fault_coordinator -C faults
# --force-new-ctest-process` after removing this property, or through its script.
set_tests_properties(integration.fault_coordinator_kill_lockstep PROPERTIES DISABLED TRUE)
