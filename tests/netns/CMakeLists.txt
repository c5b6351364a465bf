# Multi-host tests: every test makes its own network-namespace test bed (deploy/netns/testbed.sh,
# docs/TESTBED.md), runs processes on its hosts and removes it again. They need root and
# `ip netns`; without them they exit 77 and ctest reports them skipped. One test bed at a time
# (RESOURCE_LOCK netns_testbed: the teardown test checks that no test bed is left), beside tests
# of other labels; the link-cut faults bound a reaction time and run alone. DDS traffic stays inside the test bed's namespaces,
# which have no route off the machine; the domains are this suite's own (200..209), although a
# test bed cannot see any other participant anyway.
if(NOT TARGET mocam_services OR NOT TARGET mocam_trace_compare)
  return()
endif()

set(MOCAM_NETNS_DOMAIN 200)
# Figures of the fault tests (figure in netns_lib.sh), as tests/integration's.
set(MOCAM_RELIABILITY_DIR ${CMAKE_BINARY_DIR}/reliability)
# mocam_netns_test(NAME SCRIPT ARGS...)
function(mocam_netns_test name script)
  add_test(NAME netns.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(netns.${name} PROPERTIES
    LABELS "integration;netns" RESOURCE_LOCK netns_testbed TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT "MOCAM=$<TARGET_FILE:mocam>;MOCAM_TRACE_COMPARE=$<TARGET_FILE:mocam_trace_compare>;MOCAM_DOMAIN_ID=${MOCAM_NETNS_DOMAIN};MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR}")
  math(EXPR next "${MOCAM_NETNS_DOMAIN} + 1")
  set(MOCAM_NETNS_DOMAIN ${next} PARENT_SCOPE)
endfunction()

# Needs neither root nor namespaces: a bad placement or fleet is refused before anything starts.
mocam_netns_test(placement_errors placement_errors.sh)
mocam_netns_test(fleet_errors fleet_errors.sh)
# Discovery across three hosts; each run equals `mocam simulate` to 1e-9.
mocam_netns_test(discovery_multicast discovery.sh multicast)
mocam_netns_test(discovery_peers discovery.sh peers)
mocam_netns_test(discovery_server discovery.sh server)
# Mixed teams from fleet files across hosts, each ROS 2 robot behind its stand-in on its host:
# paper scenario 2 with its hunter a differential drive (TwistStamped/Odometry, the deploy fleet)
# on h3, on the copy whose prey's target is nearer (about 30 s); the five-robot team with a
# differential drive on h3 and a holonomic robot (Twist/PoseStamped) on h4.
mocam_netns_test(fleet_unicycle_hunter fleet_run.sh
  ${PROJECT_SOURCE_DIR}/tests/scenarios/ros2-hunter-short.yaml
  ${PROJECT_SOURCE_DIR}/deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml hunter:body)
mocam_netns_test(fleet_mixed_team_two_ros2 fleet_run.sh
  ${PROJECT_SOURCE_DIR}/tests/scenarios/mixed-team-short.yaml
  ${PROJECT_SOURCE_DIR}/tests/scenarios/mixed-team-short.fleet.yaml hunter_a1:body hunter_a2:world)
# Interrupted and failing runs leave no namespace, link, process or state behind.
mocam_netns_test(teardown teardown.sh)
# Faults across hosts (docs/RELIABILITY.md): hunter's host (h3) loses its link
# for 2 s mid-run of paper scenario 2; the same processes carry on once it is back.
mocam_netns_test(fault_link_cut_lockstep link_cut.sh lockstep)
mocam_netns_test(fault_link_cut_realtime link_cut.sh realtime --time-scale 5 --rate 50)
set_tests_properties(netns.fault_link_cut_lockstep netns.fault_link_cut_realtime PROPERTIES
  RUN_SERIAL TRUE)
# A bad placement or fleet starts no test bed.
set_tests_properties(netns.placement_errors netns.fleet_errors PROPERTIES RESOURCE_LOCK "")
