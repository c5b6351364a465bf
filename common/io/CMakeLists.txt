# mocam_io: the outputs of a run (trace.csv, summary.json, the gnuplot figures) and their reader.
# Pure C++ on top of mocam_core, no DDS: the central simulator and the distributed recorder write
# the same files through it.
file(GLOB MOCAM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mocam_io STATIC ${MOCAM_IO_SOURCES})
target_include_directories(mocam_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam_io
  PUBLIC mocam_core nlohmann_json::nlohmann_json
  PRIVATE mocam_warnings)
