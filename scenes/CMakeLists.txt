# supportbench::scenes — scene and graph file formats, validation, bundled scenes, and the
# per-scene camera/image/cloud formats (camera model, 16-bit PNG, BOP camera JSON, PCD).
file(GLOB SUPPORTBENCH_SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(supportbench_scenes ${SUPPORTBENCH_SCENES_SOURCES})
add_library(supportbench::scenes ALIAS supportbench_scenes)
supportbench_include_root(supportbench_scenes PUBLIC core scenes)
find_package(PNG REQUIRED)
target_link_libraries(supportbench_scenes PUBLIC supportbench_core
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG)
# The bundled scenes' folder, for the targets that read them by path (tests, benchmarks): they
# define SUPPORTBENCH_BUNDLED_SCENES_DIR to this themselves. Not a PUBLIC definition: an
# absolute path on every dependent object's command line makes ccache miss in another clone.
set(SUPPORTBENCH_BUNDLED_SCENES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/bundled" CACHE INTERNAL
  "The bundled scenes' folder")
