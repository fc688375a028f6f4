# One test executable per tests/sim/*_test.cc (sim_<stem>), linked against supportbench::sim.
# The CLI tests run the built `supportbench` binary, so they depend on it.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(sim_${name} SOURCES ${src}
    LIBS supportbench_sim supportbench_scenes supportbench_core nlohmann_json::nlohmann_json
    LABELS sim)
  add_dependencies(sim_${name} supportbench)
  target_compile_definitions(sim_${name} PRIVATE SUPPORTBENCH_CLI="$<TARGET_FILE:supportbench>")
endforeach()

# The foreign-heap test drops its heaps in a second engine, ODE (Debian's libode-dev, which
# tools/setup.sh installs).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
target_link_libraries(sim_foreign_heap_test PRIVATE PkgConfig::ODE)

# The MuJoCo removal engine's tests (sim/mujoco/).
add_subdirectory(mujoco)
