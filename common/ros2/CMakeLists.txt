# mocam_ros2_defs: the ROS 2 message definitions of ros2/mocam/msg and ros2/upstream, embedded
# at build time (embed_msgs.cmake), and the DDS↔ROS 2 name mappings. Pure: no DDS, no other
# mocam library, so the bag tools and a live view can use it anywhere.
set(MOCAM_ROS2_MSG_ROOT ${PROJECT_SOURCE_DIR}/ros2)
file(GLOB MOCAM_ROS2_MSG_FILES CONFIGURE_DEPENDS ${MOCAM_ROS2_MSG_ROOT}/mocam/msg/*.msg
     ${MOCAM_ROS2_MSG_ROOT}/upstream/*/msg/*.msg)
set(MOCAM_ROS2_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/embedded_msgs.cc)
add_custom_command(
  OUTPUT ${MOCAM_ROS2_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DMSG_ROOT=${MOCAM_ROS2_MSG_ROOT} -DOUT=${MOCAM_ROS2_EMBEDDED}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_msgs.cmake
  DEPENDS ${MOCAM_ROS2_MSG_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_msgs.cmake
  COMMENT "Embedding the ROS 2 .msg definitions of ros2/"
  VERBATIM)
add_library(mocam_ros2_defs STATIC definitions.cc ${MOCAM_ROS2_EMBEDDED})
target_include_directories(mocam_ros2_defs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam_ros2_defs PRIVATE mocam_warnings)
