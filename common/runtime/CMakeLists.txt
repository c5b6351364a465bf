# mocam_runtime: the per-robot share of the distributed run (lock-step stage machine, real-time
# agent step, plant interface). Pure: no Fast DDS header; the DDS shells in services/ feed it.
file(GLOB MOCAM_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mocam_runtime STATIC ${MOCAM_RUNTIME_SOURCES})
target_include_directories(mocam_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam_runtime PUBLIC mocam_core PRIVATE mocam_warnings)
