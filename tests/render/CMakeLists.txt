# One test executable per tests/render/*_test.cc, linked against supportbench::render.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(render_${name} SOURCES ${src}
    LIBS supportbench_render supportbench_scenes supportbench_core nlohmann_json::nlohmann_json
    LABELS render)
endforeach()
