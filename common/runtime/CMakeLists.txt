# mocam_runtime: the per-robot share of the distributed run (lock-step stage machine, real-time
# agent step, plant interface) and the run-time policy of the agent, coordinator and recorder
# (start and rejoin, stalls and holding, control periods, ready check, silence, resume points,
# the recording's end). Pure: no Fast DDS header, time passed in; the DDS shells in services/
# feed it events and carry out what it decides.
file(GLOB MOCAM_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mocam_runtime STATIC ${MOCAM_RUNTIME_SOURCES})
target_include_directories(mocam_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam_runtime PUBLIC mocam_core PRIVATE yaml-cpp mocam_warnings)
