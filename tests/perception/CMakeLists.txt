# One test executable per tests/perception/*_test.cc, linked against supportbench::perception.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(perception_${name} SOURCES ${src}
    LIBS supportbench_perception supportbench_render LABELS perception)
endforeach()
