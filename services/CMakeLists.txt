# The mocam binary: one program, one sub-command per service. Each sub-command lives in its own
# source file under services/cli and registers itself through command_registry.h; DDS services
# (coordinator, agent, recorder, launcher) add theirs from their own folders.
# `mocam run`: the launcher and its process supervisor (no DDS; services/launcher).
add_subdirectory(launcher)
file(GLOB MOCAM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
# The DDS command-line options need the DDS layer: compiled below, with the DDS services.
list(FILTER MOCAM_CLI_SOURCES EXCLUDE REGEX ".*/cli/dds_options\\.cc$")
add_executable(mocam ${MOCAM_CLI_SOURCES})
target_include_directories(mocam PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam PRIVATE mocam_core mocam_runtime mocam_io mocam_bag mocam_launcher mocam_log CLI11::CLI11 nlohmann_json::nlohmann_json mocam_warnings)

# The DDS services (coordinator, agent, recorder, robot): a library of thin shells around
# common/runtime and common/core, without CLI11 (they take plain option structs,
# services/cli/dds_options.h). Their sub-commands (services/dds/commands.cc) and the DDS
# options of the command line (services/cli/dds_options.cc) are compiled into the binary itself.
if(TARGET mocam_dds)
  file(GLOB MOCAM_SERVICES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dds/*.cc)
  list(FILTER MOCAM_SERVICES_SOURCES EXCLUDE REGEX ".*/commands\\.cc$")
  add_library(mocam_services STATIC ${MOCAM_SERVICES_SOURCES})
  target_include_directories(mocam_services PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocam_services
    PUBLIC mocam_dds mocam_bag mocam_ros2_defs mocam_runtime mocam_core mocam_io mocam_log PRIVATE mocam_warnings)
  target_sources(mocam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dds/commands.cc
                               ${CMAKE_CURRENT_SOURCE_DIR}/dds/bag_commands.cc
                               ${CMAKE_CURRENT_SOURCE_DIR}/cli/dds_options.cc)
  target_link_libraries(mocam PRIVATE mocam_services)
endif()
