# One <unit>_test.cc per unit of common/core, common/io, common/runtime, common/log and the
# launcher; each becomes its own executable.
file(GLOB MOCAM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${MOCAM_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  mocam_add_test(${name} SOURCES ${src}
                 LIBS mocam_core mocam_runtime mocam_io mocam_bag mocam_launcher mocam_log LABELS unit)
  # The repository root: tests that read its files (deploy/scenarios, tests/scenarios/bad) build
  # their paths from it, never from the working directory.
  target_compile_definitions(${name} PRIVATE MOCAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# ctest runs the tests above from the repository root; the ones that read repository files run
# once more, whole, from the build directory, so that a path relative to the root fails.
foreach(name scenario_loader_test scenario_writer_test)
  add_test(NAME ${name}.other_working_directory COMMAND ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name}.other_working_directory PROPERTIES LABELS unit TIMEOUT 600)
endforeach()
# Tests that run the mocam binary learn where it is from the environment.
