# mocam_launcher: what `mocam run` is made of. The process supervisor (fork/exec, poll, signals,
# prctl: Linux), the run plan, the console and the /dev/shm clean-up. It starts DDS programs but
# is not one: no Fast DDS header, no mocam library either (the caller passes robot ids and
# numbers), so it builds and is tested with MOCAM_WITH_DDS=OFF.
file(GLOB MOCAM_LAUNCHER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mocam_launcher STATIC ${MOCAM_LAUNCHER_SOURCES})
target_include_directories(mocam_launcher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam_launcher PRIVATE mocam_warnings)
