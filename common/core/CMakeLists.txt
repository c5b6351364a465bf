# mocam_core: the mathematics, the scenario model and its loader, the measures and the central
# simulator. No Fast DDS header may appear here (the DDS glue lives in common/dds).
file(GLOB MOCAM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mocam_core STATIC ${MOCAM_CORE_SOURCES})
target_include_directories(mocam_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocam_core
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json mocam_warnings)
