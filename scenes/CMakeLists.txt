# supportbench::scenes — scene and graph file formats, validation, bundled scenes.
file(GLOB SUPPORTBENCH_SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(supportbench_scenes ${SUPPORTBENCH_SCENES_SOURCES})
add_library(supportbench::scenes ALIAS supportbench_scenes)
target_link_libraries(supportbench_scenes PUBLIC supportbench_core PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(supportbench_scenes PUBLIC
  SUPPORTBENCH_BUNDLED_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bundled")
