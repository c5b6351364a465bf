# The mocam binary: one program, one sub-command per service. Each sub-command lives in its own
# source file under services/cli and registers itself through command_registry.h; DDS services
# (coordinator, agent, recorder, launcher) add theirs from their own folders.
file(GLOB MOCAM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(mocam ${MOCAM_CLI_SOURCES})
target_include_directories(mocam PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam PRIVATE mocam_core mocam_io CLI11::CLI11 nlohmann_json::nlohmann_json mocam_warnings)
if(TARGET mocam_services)
  target_link_libraries(mocam PRIVATE mocam_services)
endif()
