# supportbench::render — OSMesa offscreen renderer (depth, instance label, colour), the
# depth sensor model and the per-scene image/camera/cloud outputs. The link line holds only
# OSMesa for GL: glvnd's libGL/libOpenGL would silently bind every gl* call (zero depth).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

file(GLOB SUPPORTBENCH_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(supportbench_render ${SUPPORTBENCH_RENDER_SOURCES})
add_library(supportbench::render ALIAS supportbench_render)
# Beside sim, not above it: sim/render only, not the Bullet world.
supportbench_include_root(supportbench_render PUBLIC core scenes sim/render)
target_link_libraries(supportbench_render PUBLIC supportbench_scenes supportbench_core
  PRIVATE PkgConfig::OSMESA PNG::PNG nlohmann_json::nlohmann_json)
