# One <unit>_test.cc per unit of common/core and common/io; each becomes its own executable.
file(GLOB MOCAM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${MOCAM_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  mocam_add_test(${name} SOURCES ${src} LIBS mocam_core mocam_runtime mocam_io mocam_launcher
                 LABELS unit)
endforeach()
# Tests that run the mocam binary learn where it is from the environment.
