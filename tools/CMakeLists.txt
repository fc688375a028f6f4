# The `supportbench` command line; one file per subcommand under supportbench/, the list of
# them in supportbench/commands.h. Four binaries behind one command (supportbench/command.h),
# so that a process loads only what its command needs (the dynamic loader is most of the
# start-up time):
#   supportbench       the dispatcher, in C, linking libc only: prints --version and runs one
#                      of the others beside it with the same argv (supportbench/routes.h).
#   supportbench-core  extract: supportbench::core and scenes (FCL, CGAL), no Bullet or KDL.
#   supportbench-sim   everything that needs neither GL nor PCL; runs supportbench-full for
#                      the rest (render, perceive, replay, report, generate with views, table
#                      when it builds the default set). Links no OSMesa and no PCL.
#   supportbench-full  every command, with supportbench::bench_views (OSMesa, PCL).
find_package(CLI11 REQUIRED)
configure_file(supportbench/version.h.in ${CMAKE_BINARY_DIR}/generated/tools/supportbench/version.h @ONLY)

set(cli ${CMAKE_CURRENT_SOURCE_DIR}/supportbench)
# What every C++ binary has: the command line itself and extract.
add_library(supportbench_cli_core OBJECT ${cli}/run.cc ${cli}/extract.cc)
# The command line sits on top: it includes from every folder.
target_include_directories(supportbench_cli_core PUBLIC ${PROJECT_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(supportbench_cli_core PUBLIC supportbench_scenes CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt)
# The commands that simulate (Bullet), plan (KDL) or score sets.
add_library(supportbench_cli OBJECT ${cli}/groundtruth.cc ${cli}/settle.cc ${cli}/generate.cc
  ${cli}/manipulate.cc ${cli}/table.cc ${cli}/robot_table.cc)
target_link_libraries(supportbench_cli PUBLIC supportbench_cli_core supportbench_bench
  supportbench_sim_mujoco)

add_executable(supportbench ${cli}/dispatch.c)
target_include_directories(supportbench PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
# Static: no dynamic loader and no libc.so to map, about 1 ms less for every command. Not
# under the sanitizers (tools/test --sanitize), whose runtimes are shared libraries.
if(NOT SUPPORTBENCH_SANITIZED)
  target_link_options(supportbench PRIVATE -static)
endif()

add_executable(supportbench_core_cli ${cli}/main_core.cc)
set_target_properties(supportbench_core_cli PROPERTIES OUTPUT_NAME supportbench-core)
target_link_libraries(supportbench_core_cli PRIVATE supportbench_cli_core)

add_executable(supportbench_sim_cli ${cli}/main_sim.cc)
set_target_properties(supportbench_sim_cli PROPERTIES OUTPUT_NAME supportbench-sim)
target_link_libraries(supportbench_sim_cli PRIVATE supportbench_cli_core supportbench_cli)

# The commands only the full binary carries; the Python bindings run them in-process too
# (python/cli_module.cc).
add_library(supportbench_cli_full OBJECT ${cli}/render.cc ${cli}/perceive.cc ${cli}/replay.cc
  ${cli}/report.cc ${cli}/export.cc)
target_link_libraries(supportbench_cli_full PUBLIC supportbench_cli supportbench_bench_views)

add_executable(supportbench_full ${cli}/main_full.cc)
set_target_properties(supportbench_full PROPERTIES OUTPUT_NAME supportbench-full)
target_link_libraries(supportbench_full PRIVATE supportbench_cli_core supportbench_cli
  supportbench_cli_full supportbench_bench_views)
# Building (or depending on) the command builds every binary behind it.
add_dependencies(supportbench supportbench_core_cli supportbench_sim_cli supportbench_full)

include(GNUInstallDirs)
install(TARGETS supportbench supportbench_core_cli supportbench_sim_cli supportbench_full
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
