# One test executable per tests/bench/*_test.cc (bench_<stem>), linked against
# supportbench::bench. CLI tests run the built `supportbench` binary, so they depend on it.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(bench_${name} SOURCES ${src}
    LIBS supportbench_bench nlohmann_json::nlohmann_json LABELS bench)
  add_dependencies(bench_${name} supportbench)
  target_compile_definitions(bench_${name} PRIVATE SUPPORTBENCH_CLI="$<TARGET_FILE:supportbench>")
endforeach()
