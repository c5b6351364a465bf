# `mocam bag info` from the repository root (TZ=UTC, set by the test):
#   cmake -DMOCAM=<binary> -DCASE=fixture|missing|not_a_bag -P bag_info_check.cmake
# fixture:   tests/data/rosbag2/cdr_test (ros2 bag's own bag): status 0 and, line for line, the
#            text `ros2 bag info` prints for it (values from its metadata.yaml)
# missing:   a path that does not exist: status 2, "mocam: error: <path>: no such file or
#            directory" on stderr
# not_a_bag: a directory without metadata.yaml or .db3: status 2 and the reason on stderr
cmake_minimum_required(VERSION 3.25)

function(run_mocam)
  execute_process(COMMAND ${MOCAM} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(JOIN " " line mocam ${ARGN})
  set(status "${status}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
  set(report "${line}\nstatus: '${status}'\nstdout:\n${out}\nstderr:\n${err}" PARENT_SCOPE)
endfunction()

function(expect_status want)
  if(NOT status STREQUAL "${want}")
    message(FATAL_ERROR "expected exit status ${want}\n${report}")
  endif()
endfunction()

function(expect_in text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${what}'\n${report}")
  endif()
endfunction()

if(CASE STREQUAL "fixture")
  run_mocam(bag info tests/data/rosbag2/cdr_test)
  expect_status(0)
  string(CONCAT expected
    "\n"
    "Files:             cdr_test_0.db3\n"
    "Bag size:          29.4 KiB\n"
    "Storage id:        sqlite3\n"
    "ROS Distro:        unknown\n"
    "Duration:          0.151137181s\n"
    "Start:             Apr  9 2020 04:27:36.763032325 (1586406456.763032325)\n"
    "End:               Apr  9 2020 04:27:36.914169506 (1586406456.914169506)\n"
    "Messages:          7\n"
    "Topic information: Topic: /array_topic | Type: test_msgs/msg/Arrays | Count: 4 | "
    "Serialization Format: cdr\n"
    "                   Topic: /test_topic | Type: test_msgs/msg/BasicTypes | Count: 3 | "
    "Serialization Format: cdr\n"
    "Service:           0\n"
    "Service information: \n")
  if(NOT out STREQUAL expected)
    message(FATAL_ERROR "expected exactly:\n${expected}\n${report}")
  endif()
elseif(CASE STREQUAL "missing")
  run_mocam(bag info tests/data/rosbag2/does-not-exist)
  expect_status(2)
  expect_in("${err}" "mocam: error: tests/data/rosbag2/does-not-exist: no such file or directory")
elseif(CASE STREQUAL "not_a_bag")
  run_mocam(bag info tests/data/rosbag2)
  expect_status(2)
  expect_in("${err}" "mocam: error: tests/data/rosbag2: no metadata.yaml and no .db3 file: not a bag")
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
