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

# Opt-in browser check (label `browser`): report.html of a 2-scene set (robot tables on) in
# headless Chromium at 1280 px: a screenshot of the first worst scene (the judged edges over
# the image), and a DOM check that no table is wider than its box and the page does not
# scroll sideways. Skipped (exit 77) without chromium. Run: cd build && ctest -L browser
# (about 2 min on 2 shared cores, most of it the robot's executions).
add_test(NAME bench_report_browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:supportbench>
    ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
set_tests_properties(bench_report_browser PROPERTIES LABELS "opt-in;browser" TIMEOUT 1800
  SKIP_RETURN_CODE 77)
