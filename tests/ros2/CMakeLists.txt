# tests/ros2: ROS 2 compatibility of the robot-facing endpoints, checked against the real ROS 2
# definitions (docs/DDS.md, "ROS 2 compatibility, checked").
#  * ros2.fixtures.generate (fixture setup): tests/ros2/generate_fixtures.js checks idl/mocam.idl
#    against the .msg files of ros2/upstream (the real ROS 2 ones) and ros2/mocam (mocam's
#    package, also against rosidl's naming rules) and writes CDR fixtures with an independent
#    ROS 2 serialiser. Needs node and `npm ci` in tests/ros2; fails without them.
#  * ros2.fixtures.checked_in: the regenerated fixtures equal tests/ros2/fixtures.json.
#  * ros2.fixtures.rejects_mismatches: broken copies of ros2/mocam (a rosidl-invalid name, a
#    bound, a type, a constant, a missing field) fail the comparison, each naming its cause.
#  * ros2_wire_test: mocam's bytes equal the fixtures' and decode to their values (no DDS).
#  * ros2_definitions_test, ros2.definitions.foxglove: the definitions built into mocam
#    (common/ros2) in rosbag2's form, parsed by Foxglove's parser and (de)serialising the fixtures.
#  * ros2_qos_test: the request/offer rules against ROS 2's profiles, type names, no key (no DDS);
#    ros2_qos_dds_test: the same endpoints on one confined participant (domain 217).
set(MOCAM_ROS2_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/fixtures.json)

add_test(NAME ros2.fixtures.generate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fixtures.sh generate ${PROJECT_SOURCE_DIR}
                 ${MOCAM_ROS2_FIXTURES})
set_tests_properties(ros2.fixtures.generate PROPERTIES FIXTURES_SETUP ros2_fixtures
                     LABELS unit TIMEOUT 120)
add_test(NAME ros2.fixtures.checked_in
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fixtures.sh compare ${PROJECT_SOURCE_DIR}
                 ${MOCAM_ROS2_FIXTURES})
set_tests_properties(ros2.fixtures.checked_in PROPERTIES FIXTURES_REQUIRED ros2_fixtures
                     LABELS unit)

add_test(NAME ros2.fixtures.rejects_mismatches
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fixtures.sh mismatches ${PROJECT_SOURCE_DIR})
set_tests_properties(ros2.fixtures.rejects_mismatches PROPERTIES LABELS unit TIMEOUT 120)

add_executable(ros2_wire_test ros2_wire_test.cc)
target_link_libraries(ros2_wire_test PRIVATE GTest::gtest_main mocam_msgs mocam_ros2_defs
                      nlohmann_json::nlohmann_json mocam_warnings)
target_compile_definitions(ros2_wire_test PRIVATE MOCAM_ROS2_FIXTURES="${MOCAM_ROS2_FIXTURES}")
set_target_properties(ros2_wire_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(ros2_wire_test
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS unit FIXTURES_REQUIRED ros2_fixtures
  DISCOVERY_TIMEOUT 60)

# ROS 2's QoS profiles as rmw_fastrtps sets them, and the request/offered rules.
add_library(mocam_ros2_qos_support STATIC ros2_qos.cc)
target_link_libraries(mocam_ros2_qos_support PUBLIC mocam_dds PRIVATE mocam_warnings)
mocam_add_test(ros2_qos_test SOURCES ros2_qos_test.cc LIBS mocam_ros2_qos_support LABELS unit)
mocam_add_test(ros2_qos_dds_test SOURCES ros2_qos_dds_test.cc
               LIBS mocam_ros2_qos_support mocam_dds_test_support LABELS dds)

# The embedded ROS 2 definitions (common/ros2): unit test, and a dump that
# check_definitions.js parses with Foxglove's parser and uses to (de)serialise the fixtures.
mocam_add_test(ros2_definitions_test SOURCES ros2_definitions_test.cc LIBS mocam_ros2_defs
               LABELS unit)
add_executable(ros2_definitions_dump dump_definitions.cc)
target_link_libraries(ros2_definitions_dump PRIVATE mocam_ros2_defs nlohmann_json::nlohmann_json
                      mocam_warnings)
set_target_properties(ros2_definitions_dump PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/tests)
add_test(NAME ros2.definitions.foxglove
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fixtures.sh definitions ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:ros2_definitions_dump> ${MOCAM_ROS2_FIXTURES})
set_tests_properties(ros2.definitions.foxglove PROPERTIES FIXTURES_REQUIRED ros2_fixtures
                     LABELS unit TIMEOUT 120)

# ros2.read_bag: a bag of BagWriter (common/bag) decoded by the independent reader read_bag.js
# (@foxglove/rosbag2-web, @foxglove/rosmsg2-serialization) from its embedded definitions
# (tests/ros2/read_bag_check.cmake). Needs node and `npm ci` in tests/ros2, like the fixtures.
add_executable(bag_sample_writer bag_sample_writer.cc)
target_link_libraries(bag_sample_writer PRIVATE mocam_bag mocam_warnings)
add_test(NAME ros2.read_bag
         COMMAND ${CMAKE_COMMAND} -DWRITER=$<TARGET_FILE:bag_sample_writer>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/read_bag
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/read_bag_check.cmake)
set_tests_properties(ros2.read_bag PROPERTIES FIXTURES_REQUIRED ros2_fixtures LABELS unit
                     TIMEOUT 120)
