# tests/dds: the DDS layer. Pure units run without a participant; the DDS tests use the local
# (confined) profile, each on its own domain id (150..179, see dds_test_support.h and
# docs/DDS.md), and check at the end that their sockets were on loopback and that no file of
# theirs is left in /dev/shm.
add_library(mocam_dds_test_support STATIC dds_test_support.cc)
target_link_libraries(mocam_dds_test_support PUBLIC mocam_dds GTest::gtest PRIVATE mocam_warnings)

# No DDS at all (not even the generated types).
foreach(name identity_test initial_peers_test participant_options_test sender_registry_test
             state_filter_test topics_test participant_id_test)
  mocam_add_test(${name} SOURCES ${name}.cc LIBS mocam_dds_logic LABELS unit)
endforeach()

# What the bag recorder records of a discovered writer (pure, with the embedded ROS 2 definitions).
mocam_add_test(bag_topics_test SOURCES bag_topics_test.cc LIBS mocam_dds_logic mocam_ros2_defs
               LABELS unit)

# Generated types and CDR, but no participant.
mocam_add_test(conversions_test SOURCES conversions_test.cc LIBS mocam_dds_test_support
               LABELS unit)
mocam_add_test(key_safe_type_test SOURCES key_safe_type_test.cc LIBS mocam_dds_test_support
               LABELS unit)

# Topic QoS policy only (no participant).
mocam_add_test(qos_test SOURCES qos_test.cc LIBS mocam_dds LABELS unit)

# Participant QoS only (profiles loaded, no participant created).
mocam_add_test(lan_peers_qos_test SOURCES lan_peers_qos_test.cc LIBS mocam_dds_test_support
               LABELS unit)

# Participants on loopback.
foreach(name participant_test pubsub_test)
  mocam_add_test(${name} SOURCES ${name}.cc LIBS mocam_dds_test_support LABELS dds)
endforeach()

# The services' state readers and writers (services/dds/state_readers.h, state_writer.h).
mocam_add_test(state_topics_test SOURCES state_topics_test.cc
               LIBS mocam_dds_test_support mocam_services LABELS dds)

add_executable(dds_test_child dds_test_child.cc)
target_link_libraries(dds_test_child PRIVATE mocam_dds mocam_warnings)
set_target_properties(dds_test_child PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
mocam_add_test(multiprocess_test SOURCES multiprocess_test.cc LIBS mocam_dds_test_support
               LABELS dds)
target_compile_definitions(multiprocess_test
                           PRIVATE MOCAM_DDS_TEST_CHILD="$<TARGET_FILE:dds_test_child>"
                                   MOCAM_DDS_PROFILES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/deploy/profiles")
add_dependencies(multiprocess_test dds_test_child)

# The ROS 2 robot seam (services/dds/ros2_plant.h): domain 230.
mocam_add_test(ros2_plant_test SOURCES ros2_plant_test.cc
               LIBS mocam_dds_test_support mocam_services LABELS dds)

# `mocam robot --fleet` speaks its fleet entry's topics, types and frames (the mocam binary as a
# child process): domain 176.
mocam_add_test(robot_service_test SOURCES robot_service_test.cc
               LIBS mocam_dds_test_support mocam_runtime LABELS dds)
target_compile_definitions(robot_service_test PRIVATE MOCAM_BINARY="$<TARGET_FILE:mocam>")
add_dependencies(robot_service_test mocam)

# `mocam summary BAG` (services/dds/run_from_bag.h): a lock-step run's files rebuilt from its bag
# equal the recorder's; no participant.
mocam_add_test(run_from_bag_test SOURCES run_from_bag_test.cc
               LIBS mocam_dds_test_support mocam_services LABELS unit)

# `mocam replay` of a type mocam does not know (std_msgs/msg/String, the rosbag2 `talker`
# fixture), received byte for byte (services/dds/raw_type.h): domain 146.
mocam_add_test(replay_raw_test SOURCES replay_raw_test.cc
               LIBS mocam_dds_test_support mocam_services LABELS dds)
target_compile_definitions(replay_raw_test PRIVATE MOCAM_BINARY="$<TARGET_FILE:mocam>"
                                                   MOCAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(replay_raw_test mocam)
