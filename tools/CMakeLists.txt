# The `supportbench` command line; one file per subcommand under supportbench/, the list of
# them in supportbench/commands.h. Two binaries behind one command (supportbench/command.h):
#   supportbench       everything that needs neither GL nor PCL; runs supportbench-full for
#                      the rest (render, perceive, replay, report, generate with views, table
#                      when it builds the default set). Links no OSMesa and no PCL.
#   supportbench-full  every command, with supportbench::bench_views (OSMesa, PCL).
find_package(CLI11 REQUIRED)
configure_file(supportbench/version.h.in ${CMAKE_BINARY_DIR}/generated/tools/supportbench/version.h @ONLY)

set(cli ${CMAKE_CURRENT_SOURCE_DIR}/supportbench)
add_library(supportbench_cli OBJECT ${cli}/run.cc ${cli}/extract.cc ${cli}/groundtruth.cc ${cli}/settle.cc
  ${cli}/generate.cc ${cli}/manipulate.cc ${cli}/table.cc ${cli}/robot_table.cc)
target_include_directories(supportbench_cli PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(supportbench_cli PUBLIC supportbench_bench CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt)

add_executable(supportbench ${cli}/main.cc)
target_link_libraries(supportbench PRIVATE supportbench_cli)

add_executable(supportbench_full ${cli}/main_full.cc ${cli}/render.cc ${cli}/perceive.cc
  ${cli}/replay.cc ${cli}/report.cc)
set_target_properties(supportbench_full PROPERTIES OUTPUT_NAME supportbench-full)
target_link_libraries(supportbench_full PRIVATE supportbench_cli supportbench_bench_views)
# Building (or depending on) the command builds both halves.
add_dependencies(supportbench supportbench_full)

include(GNUInstallDirs)
install(TARGETS supportbench supportbench_full RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT tools)
