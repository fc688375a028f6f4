# One test executable per tests/perception/*_test.cc, linked against supportbench::perception.
# perceive_cli_test runs the built `supportbench` binary.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(perception_${name} SOURCES ${src}
    LIBS supportbench_perception supportbench_render nlohmann_json::nlohmann_json
    LABELS perception)
  if(name STREQUAL "perceive_cli_test")
    add_dependencies(perception_${name} supportbench)
    target_compile_definitions(perception_${name} PRIVATE
      SUPPORTBENCH_CLI="$<TARGET_FILE:supportbench>")
  endif()
endforeach()
