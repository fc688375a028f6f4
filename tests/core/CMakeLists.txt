# One test executable per tests/core/*_test.cc, linked against supportbench::core only,
# which proves the core links without Bullet, OSMesa or PCL.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(core_${name} SOURCES ${src} LIBS supportbench_core LABELS core)
endforeach()
