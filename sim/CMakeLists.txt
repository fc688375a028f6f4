# supportbench::sim — Bullet world (double precision), pile generation, ground truth by
# removal; links no GL. The OSMesa renderer is its own target in render/ so that its link
# line holds only OSMesa for GL (see shared notes on glvnd).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(TBB REQUIRED)

file(GLOB SUPPORTBENCH_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(supportbench_sim ${SUPPORTBENCH_SIM_SOURCES})
add_library(supportbench::sim ALIAS supportbench_sim)
supportbench_include_root(supportbench_sim PUBLIC core scenes sim)
target_link_libraries(supportbench_sim PUBLIC supportbench_scenes supportbench_core
  PkgConfig::BULLET TBB::tbb PRIVATE nlohmann_json::nlohmann_json fmt::fmt)

add_subdirectory(render)
add_subdirectory(mujoco)
