# One test executable per tests/bench/*_test.cc (bench_<stem>), linked against
# supportbench::bench (and supportbench::bench_views for what renders or perceives). CLI tests
# run the built `supportbench` binary, so they depend on it.
set(views_tests dataset_test replay_test report_test views_test)
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  set(lib supportbench_bench)
  if(name IN_LIST views_tests)
    set(lib supportbench_bench_views)
  endif()
  supportbench_add_test(bench_${name} SOURCES ${src}
    LIBS ${lib} nlohmann_json::nlohmann_json LABELS bench)
  add_dependencies(bench_${name} supportbench)
  target_compile_definitions(bench_${name} PRIVATE SUPPORTBENCH_CLI="$<TARGET_FILE:supportbench>")
endforeach()
