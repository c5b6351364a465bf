# Multi-process tests: every robot its own process over DDS, confined to loopback (the default
# `local` profile), each test on its own DDS domain. Where `unshare --mount` works (root), each
# test runs with its own empty /dev/shm (private_shm.sh), so that tests run side by side and the
# /dev/shm check before and after sees only the test's own files; timing-sensitive tests (the
# fault tests that bound a reaction time, message loss) still run alone (RUN_SERIAL). Without
# it every test runs alone, as the shared /dev/shm check requires.
if(NOT TARGET mocam_services)
  return()
endif()

add_executable(mocam_trace_compare trace_compare.cc)
target_link_libraries(mocam_trace_compare PRIVATE mocam_io mocam_warnings)
add_executable(mocam_rogue rogue.cc)
target_link_libraries(mocam_rogue PRIVATE mocam_services mocam_warnings)
add_executable(mocam_robot_standin robot_standin.cc)
target_link_libraries(mocam_robot_standin PRIVATE mocam_services mocam_warnings)
add_executable(mocam_bag_check bag_check.cc)
target_link_libraries(mocam_bag_check PRIVATE mocam_bag mocam_dds mocam_io mocam_warnings)
set_target_properties(mocam_trace_compare mocam_rogue mocam_robot_standin mocam_bag_check PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

execute_process(COMMAND unshare --mount --propagation private -- true
  RESULT_VARIABLE MOCAM_UNSHARE_STATUS OUTPUT_QUIET ERROR_QUIET)
if(MOCAM_UNSHARE_STATUS EQUAL 0)
  set(MOCAM_IT_LAUNCH ${CMAKE_CURRENT_SOURCE_DIR}/private_shm.sh)
  set(MOCAM_IT_PARALLEL TRUE)
else()
  message(STATUS "unshare --mount fails here: the integration tests run one at a time")
  set(MOCAM_IT_LAUNCH "")
  set(MOCAM_IT_PARALLEL FALSE)
endif()

set(MOCAM_IT_DOMAIN 180)
# mocam_integration_test(NAME ARGS... [SCRIPT script] [ENV VAR=VALUE...] [SERIAL])
# SERIAL: the test bounds a reaction time and runs alone.
# Lock-step teams of five or more robots are CPU-bound (each stage wakes every agent): they also
# run alone, or a second test beside them halves their rate and the run outlasts its limit.
function(mocam_integration_test name)
  cmake_parse_arguments(ARG "SERIAL" "SCRIPT" "ARGS;ENV" ${ARGN})
  if(NOT ARG_SCRIPT)
    set(ARG_SCRIPT team_run.sh)
  endif()
  math(EXPR domain "${MOCAM_IT_DOMAIN} + 1")
  set(MOCAM_IT_DOMAIN ${domain} PARENT_SCOPE)
  set(serial TRUE)
  if(MOCAM_IT_PARALLEL AND NOT ARG_SERIAL)
    set(serial FALSE)
  endif()
  add_test(NAME integration.${name}
    COMMAND ${MOCAM_IT_LAUNCH} ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SCRIPT} ${ARG_ARGS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(integration.${name} PROPERTIES
    LABELS integration RUN_SERIAL ${serial} TIMEOUT 600
    ENVIRONMENT "MOCAM=$<TARGET_FILE:mocam>;MOCAM_TRACE_COMPARE=$<TARGET_FILE:mocam_trace_compare>;MOCAM_ROGUE=$<TARGET_FILE:mocam_rogue>;MOCAM_ROBOT_STANDIN=$<TARGET_FILE:mocam_robot_standin>;MOCAM_BAG_CHECK=$<TARGET_FILE:mocam_bag_check>;MOCAM_DOMAIN_ID=${domain};${ARG_ENV}")
endfunction()

set(S ${PROJECT_SOURCE_DIR}/deploy/scenarios)
mocam_integration_test(lockstep_paper1 ARGS ${S}/paper-scenario-1.yaml lockstep
  ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(lockstep_paper2 ARGS ${S}/paper-scenario-2.yaml lockstep
  ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(lockstep_two_hunters_one_prey
  ARGS ${S}/two-hunters-one-prey.yaml lockstep ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(lockstep_two_prey_three_hunters SERIAL
  ARGS ${S}/two-prey-three-hunters.yaml lockstep ENV EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(realtime_paper2
  ARGS ${S}/paper-scenario-2.yaml realtime --time-scale 10 --rate 50 ENV EXPECT_L_MONOTONE=1)
# The mode, rate and time scale come from the scenario's run block here.
mocam_integration_test(realtime_eight_robots
  ARGS ${S}/eight-robots-obstacles.yaml from-scenario ENV EXPECT_L_MONOTONE=1)
mocam_integration_test(late_joining_agent ARGS ${S}/paper-scenario-1.yaml lockstep
  ENV LATE_AGENT=hunter LATE_DELAY=3 EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(rogue_flood ARGS ${S}/paper-scenario-2.yaml lockstep
  ENV ROGUE_TARGET=prey ROGUE_AS=hunter EXPECT_EQUAL_TO_SIMULATE=1)
mocam_integration_test(launcher_paper1 SCRIPT launcher_run.sh ARGS ${S}/paper-scenario-1.yaml)
# Differential drives and speed limits that bind (docs/MATH.md E, F): lock-step equals `mocam
# simulate` to the bit, headings, v and ω included; real time converges with every commanded
# speed and turn rate within its limit, and the unicycle's agent refuses a driver plant.
set(T ${PROJECT_SOURCE_DIR}/tests/scenarios)
mocam_integration_test(lockstep_unicycles_binding_limits
  ARGS ${T}/unicycles-binding-limits.yaml lockstep
  ENV EXPECT_EQUAL_TO_SIMULATE=1 TRACE_TOLERANCE=0 EXPECT_LIMITS_HELD=1)
mocam_integration_test(realtime_unicycles_binding_limits
  ARGS ${T}/unicycles-binding-limits.yaml realtime --time-scale 5 --rate 50
  ENV EXPECT_L_MONOTONE=1 EXPECT_LIMITS_HELD=1 REFUSED_DRIVER=hunter)
# The deploy scenarios with unicycles: the same checks over whole runs.
foreach(name paper-scenario-2-unicycle-hunter mixed-team-speed-limits)
  string(REPLACE "-" "_" test_name ${name})
  mocam_integration_test(lockstep_${test_name} ARGS ${S}/${name}.yaml lockstep
    ENV EXPECT_EQUAL_TO_SIMULATE=1 TRACE_TOLERANCE=0 EXPECT_LIMITS_HELD=1)
  mocam_integration_test(realtime_${test_name}
    ARGS ${S}/${name}.yaml realtime --time-scale 10 --rate 50 ENV EXPECT_LIMITS_HELD=1)
endforeach()
# Faults (docs/RELIABILITY.md); figures go to build/reliability/*.tsv.
set(MOCAM_RELIABILITY_DIR ${CMAKE_BINARY_DIR}/reliability)
# Both bound how soon the dependent robot notices the loss: alone.
mocam_integration_test(fault_agent_kill_lockstep SCRIPT fault_agent_kill.sh SERIAL
  ARGS ${S}/paper-scenario-2.yaml lockstep hunter prey
  ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})
mocam_integration_test(fault_agent_kill_realtime SCRIPT fault_agent_kill.sh SERIAL
  ARGS ${S}/paper-scenario-2.yaml realtime hunter prey --time-scale 5 --rate 50
  ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})
mocam_integration_test(fault_coordinator_kill_lockstep SCRIPT fault_coordinator_kill.sh
  ARGS ${S}/paper-scenario-2.yaml lockstep ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})

# Message loss: every process of the run sends through Fast DDS's test UDPv4 transport, which
# drops 10 % / 30 % of the RTPS messages (MOCAM_DDS_DROP_PERCENT, docs/DDS.md); each test first
# runs the same scenario without loss as the baseline of its figures. Domains 220..223, fixed, so
# that tests added above do not move them onto a domain another build's test may be using.
set(MOCAM_IT_DOMAIN 219)
# The lock-step run with loss may take many times the run without loss on a loaded machine, s
# (docs/RELIABILITY.md).
set(loss_run_timeout_10 900)
set(loss_run_timeout_30 1800)
# At 30 % every lock-step step pays for several repair rounds: the same run with a fifth of the
# steps (RK4 h = 0.05 s) keeps the test within minutes.
set(loss_lockstep_scenario_10 ${S}/paper-scenario-2.yaml)
set(loss_lockstep_scenario_30 ${T}/paper-scenario-2-step-0.05.yaml)
foreach(percent 10 30)
  mocam_integration_test(fault_message_loss_${percent}_lockstep SCRIPT fault_message_loss.sh SERIAL
    ARGS ${loss_lockstep_scenario_${percent}} lockstep ${percent}
    ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR} RUN_TIMEOUT_S=${loss_run_timeout_${percent}})
  # Lock-step pays every lost message with a repair (heartbeat period 10 ms), docs/RELIABILITY.md.
  math(EXPR loss_test_timeout "2 * ${loss_run_timeout_${percent}} + 300")
  set_tests_properties(integration.fault_message_loss_${percent}_lockstep PROPERTIES
    TIMEOUT ${loss_test_timeout})
  mocam_integration_test(fault_message_loss_${percent}_realtime SCRIPT fault_message_loss.sh SERIAL
    ARGS ${S}/paper-scenario-2.yaml realtime ${percent} --time-scale 5 --rate 50
    ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})
endforeach()
# On by default; -DMOCAM_MESSAGE_LOSS_TESTS=OFF skips them (the lock-step 30 % run takes minutes).
option(MOCAM_MESSAGE_LOSS_TESTS "enable the message-loss fault tests (slow)" ON)
if(NOT MOCAM_MESSAGE_LOSS_TESTS)
  foreach(percent 10 30)
    set_tests_properties(integration.fault_message_loss_${percent}_lockstep
      integration.fault_message_loss_${percent}_realtime PROPERTIES DISABLED TRUE)
  endforeach()
endif()

# The coordinator's failure paths (docs/RELIABILITY.md, "Failure paths"): each ends the run
# non-zero and every process it started with it. Domains 226..229, fixed.
set(MOCAM_IT_DOMAIN 225)
# A robot whose agent never starts; the ready check gives up after 5 s.
mocam_integration_test(coordinator_ready_timeout SCRIPT coordinator_ready_timeout.sh
  ARGS ${S}/paper-scenario-1.yaml hunter 5)
# An agent SIGKILLed and never restarted, real time: STOP after the 3 s lost timeout (bounded
# to 1 s: alone).
mocam_integration_test(fault_agent_silent_realtime SCRIPT fault_agent_silent.sh SERIAL
  ARGS ${S}/paper-scenario-2.yaml hunter 3 --time-scale 5 --rate 50
  ENV MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})
# t_max 10 s, where paper scenario 1 converges at t = 85.87 s: DONE at t_max, exit 1.
mocam_integration_test(t_max_not_converged_lockstep SCRIPT t_max_not_converged.sh
  ARGS ${S}/paper-scenario-1.yaml lockstep 10)
# Bad scenario files: exit 2 before joining DDS (the domain is the control run's).
mocam_integration_test(coordinator_bad_scenario SCRIPT coordinator_bad_scenario.sh
  ARGS ${S}/paper-scenario-1.yaml)

# The robot driver seam (docs/DDS.md, "Robot drivers"): the shadowee's agent with --plant driver
# and `mocam robot` (no fleet file: the default interface) as its robot; the robot is killed
# mid-run and restarted. Domain 231, fixed (230: tests/dds/driver_plant_test; 232, the port
# formula's last domain, did not work: "Calculated port number is too high").
set(MOCAM_IT_DOMAIN 230)
# Time scale 1 (a ROS 2 plant refuses any other): a scenario that converges in about 25 s.
mocam_integration_test(robot_driver_realtime SCRIPT robot_run.sh
  ARGS ${T}/ros2-hunter-short.yaml prey
  ENV KILL_ROBOT=1 MOCAM_RELIABILITY_DIR=${MOCAM_RELIABILITY_DIR})

# A ROS 2 robot's agent ended by SIGTERM or SIGINT mid-run: the last command on its topic is zero
# (docs/DDS.md, "Robot drivers", safety); first, a ROS 2 plant at time scale 5 is refused.
# Domains 224 and 225, fixed.
set(MOCAM_IT_DOMAIN 223)
foreach(signal TERM INT)
  mocam_integration_test(ros2_agent_sig${signal} SCRIPT ros2_agent_signal.sh
    ARGS ${S}/paper-scenario-2.yaml prey 0 25 ${signal} --rate 50)
endforeach()
# A unicycle hunter behind ROS 2 topics from a fleet file (TwistStamped body frame, Odometry in
# odom with an origin), with mocam_robot_standin as the robot. Domain 219, fixed.
set(MOCAM_IT_DOMAIN 218)
mocam_integration_test(ros2_fleet_unicycle SCRIPT ros2_fleet_run.sh
  ARGS ${S}/paper-scenario-2-unicycle-hunter.yaml --rate 50)
# An observed shadowee (plant: observed in a fleet file) moving on its own, chased by a simulated
# hunter. Domain 218, fixed.
set(MOCAM_IT_DOMAIN 217)
mocam_integration_test(ros2_observed_prey SCRIPT ros2_observed_run.sh
  ARGS ${S}/paper-scenario-2.yaml --rate 50)

# Mixed teams from a fleet file in one command, `mocam run --fleet --simulate-robots`, each ROS 2
# robot behind `mocam robot --fleet` (docs/ROBOTS.md): paper scenario 2 with the hunter a
# differential drive on TwistStamped/Odometry (the deploy fleet file, on a copy of the scenario
# whose prey's target is nearer: about 30 s of wall clock); a five-robot team with two ROS 2
# robots of different interfaces (TwistStamped/Odometry body, Twist/PoseStamped world in a
# turned frame), the others sim (about 45 s). fleet_team_run.sh without VIA_RUN starts the same
# processes one by one. Domains 140, 141, fixed.
set(MOCAM_IT_DOMAIN 139)
mocam_integration_test(run_fleet_unicycle_hunter_ros2 SCRIPT fleet_team_run.sh
  ARGS ${T}/ros2-hunter-short.yaml
       ${PROJECT_SOURCE_DIR}/deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml hunter:body
  ENV VIA_RUN=1 EXPECT_LIMITS_HELD=1
      "EXPECT_BAG=/tb3_1/cmd_vel=geometry_msgs/msg/TwistStamped /tb3_1/odom=nav_msgs/msg/Odometry /mocam/robot/hunter/state=mocam/msg/RobotState /mocam/robot/prey/state=mocam/msg/RobotState")
mocam_integration_test(run_fleet_mixed_team_two_ros2 SCRIPT fleet_team_run.sh
  ARGS ${T}/mixed-team-short.yaml ${T}/mixed-team-short.fleet.yaml hunter_a1:body hunter_a2:world
  ENV VIA_RUN=1 EXPECT_LIMITS_HELD=1
      "EXPECT_BAG=/tb3_2/cmd_vel=geometry_msgs/msg/TwistStamped /tb3_2/odom=nav_msgs/msg/Odometry /omni_1/cmd_vel=geometry_msgs/msg/Twist /mocap/omni_1/pose=geometry_msgs/msg/PoseStamped")

# Stalls (docs/MATH.md I): a shadowee boxed by obstacles ends "stalled", in lock-step equal to
# `mocam simulate` to the bit, and in real time. Domains 210 and 216, fixed.
set(MOCAM_IT_DOMAIN 209)
mocam_integration_test(lockstep_stalled SCRIPT stalled_run.sh
  ARGS ${T}/stalls/boxed-by-obstacles.yaml lockstep)
set(MOCAM_IT_DOMAIN 215)
mocam_integration_test(realtime_stalled SCRIPT stalled_run.sh
  ARGS ${T}/stalls/boxed-by-obstacles.yaml realtime --time-scale 5 --rate 50)

# Observed shadowees (docs/ROBOTS.md): a prey mocam never commands, moved by `mocam robot` on a
# circle (PoseStamped) and on a lawn-mower path (Odometry in a placed odom frame), chased with the
# CCL held, from `mocam run --fleet --simulate-robots`. Domains 180 and 199, fixed.
set(MOCAM_IT_DOMAIN 179)
mocam_integration_test(run_fleet_observed_prey_circle SCRIPT observed_run.sh
  ARGS ${T}/observed-prey.yaml ${T}/observed-prey-circle.fleet.yaml prey hunter
  ENV "PATH_CHECK=circle 2 6 2")
set(MOCAM_IT_DOMAIN 198)
mocam_integration_test(run_fleet_observed_prey_lawn_mower SCRIPT observed_run.sh
  ARGS ${T}/observed-prey.yaml ${T}/observed-prey-lawn-mower.fleet.yaml prey hunter
  ENV "PATH_CHECK=moved 3")

# The bags of a run (docs/OUTPUTS.md, "The bag"): a lock-step `mocam run` of paper scenario 2 at
# h = 0.05 s (about 6 s), its own bag against its trace, `mocam record` joining it late and one
# killed by SIGKILL mid-run; both readers, mocam's and tests/ros2/read_bag.js (needs `npm ci` in
# tests/ros2). Domain 142, fixed (232..239, past the port formula's limit, do not work).
set(MOCAM_IT_DOMAIN 141)
mocam_integration_test(bag_lockstep_run SCRIPT bag_run.sh
  ARGS ${T}/paper-scenario-2-step-0.05.yaml)

# A run's bag reproduces it (bag_replay_run.sh): `mocam summary BAG` rebuilds trace.csv,
# summary.json and scenario.yaml byte for byte, and `mocam replay BAG` into a fresh recorder
# records the same trace. Fixed domains 143, 144 (the brief's 240..247 are past the port
# formula's limit, 232).
add_test(NAME integration.bag_replay_lockstep
  COMMAND ${MOCAM_IT_LAUNCH} ${CMAKE_CURRENT_SOURCE_DIR}/bag_replay_run.sh
          ${S}/paper-scenario-1.yaml 3 --mode lockstep
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(integration.bag_replay_lockstep PROPERTIES
  LABELS integration RUN_SERIAL $<NOT:$<BOOL:${MOCAM_IT_PARALLEL}>> TIMEOUT 300
  ENVIRONMENT "MOCAM=$<TARGET_FILE:mocam>;MOCAM_DOMAIN_ID=143")
add_test(NAME integration.bag_replay_realtime
  COMMAND ${MOCAM_IT_LAUNCH} ${CMAKE_CURRENT_SOURCE_DIR}/bag_replay_run.sh
          ${S}/paper-scenario-2.yaml 20 --mode realtime --time-scale 10 --rate 50
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(integration.bag_replay_realtime PROPERTIES
  LABELS integration RUN_SERIAL $<NOT:$<BOOL:${MOCAM_IT_PARALLEL}>> TIMEOUT 300
  ENVIRONMENT "MOCAM=$<TARGET_FILE:mocam>;MOCAM_DOMAIN_ID=144")

# A recorded robot's odometry drives an observed shadowee (bag_observed_run.sh): a bag of
# nav_msgs/msg/Odometry on the circle (mocam_odometry_bag), `mocam replay` into `mocam run
# --fleet` with the prey `plant: observed`; the hunter captures it. Fixed domain 145.
add_executable(mocam_odometry_bag odometry_bag.cc)
target_link_libraries(mocam_odometry_bag PRIVATE mocam_dds mocam_bag mocam_ros2_defs
                      mocam_warnings)
set_target_properties(mocam_odometry_bag PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME integration.bag_replay_observed_prey
  COMMAND ${MOCAM_IT_LAUNCH} ${CMAKE_CURRENT_SOURCE_DIR}/bag_observed_run.sh
          ${T}/observed-prey.yaml ${T}/observed-prey-odometry-bag.fleet.yaml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(integration.bag_replay_observed_prey PROPERTIES
  LABELS integration RUN_SERIAL $<NOT:$<BOOL:${MOCAM_IT_PARALLEL}>> TIMEOUT 300
  ENVIRONMENT "MOCAM=$<TARGET_FILE:mocam>;MOCAM_ODOMETRY_BAG=$<TARGET_FILE:mocam_odometry_bag>;MOCAM_DOMAIN_ID=145")
