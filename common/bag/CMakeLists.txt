# mocam_bag: rosbag2 bags in SQLite storage (bag.h, docs/OUTPUTS.md "The bag"). Pure C++ on
# SQLite and yaml-cpp, no DDS: the recorder writes, and replay, summary and `mocam bag` read,
# through it.
find_package(SQLite3 REQUIRED)
file(GLOB MOCAM_BAG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mocam_bag STATIC ${MOCAM_BAG_SOURCES})
target_include_directories(mocam_bag PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam_bag PRIVATE SQLite::SQLite3 yaml-cpp mocam_log mocam_warnings)
