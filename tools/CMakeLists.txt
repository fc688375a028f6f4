# The `supportbench` command line; one file per subcommand under supportbench/.
find_package(CLI11 REQUIRED)
configure_file(supportbench/version.h.in ${CMAKE_BINARY_DIR}/generated/tools/supportbench/version.h @ONLY)

file(GLOB SUPPORTBENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/supportbench/*.cc)
add_executable(supportbench ${SUPPORTBENCH_CLI_SOURCES})
target_include_directories(supportbench PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(supportbench PRIVATE supportbench_scenes supportbench_core CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt)
# Later layers join the command line as they exist.
foreach(lib supportbench_bench supportbench_robot supportbench_sim supportbench_render supportbench_perception)
  if(TARGET ${lib})
    target_link_libraries(supportbench PRIVATE ${lib})
  endif()
endforeach()
