# supportbench::bench — scoring, comparison tables, scene folders and manifests; links no GL
# or PCL. supportbench::bench_views — what renders (OSMesa) or perceives (PCL): rendered
# views, the default set, replay, the set report. Plus the performance benchmarks
# (bench/perf/*.cc, one executable each, not part of ctest).
find_package(TBB REQUIRED)
set(SUPPORTBENCH_BENCH_VIEWS_SOURCES views.cc replay.cc report.cc)
file(GLOB SUPPORTBENCH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(TRANSFORM SUPPORTBENCH_BENCH_VIEWS_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM SUPPORTBENCH_BENCH_SOURCES ${SUPPORTBENCH_BENCH_VIEWS_SOURCES})

add_library(supportbench_bench ${SUPPORTBENCH_BENCH_SOURCES})
add_library(supportbench::bench ALIAS supportbench_bench)
supportbench_include_root(supportbench_bench PUBLIC core scenes sim robot bench)
target_link_libraries(supportbench_bench PUBLIC supportbench_robot supportbench_sim
  supportbench_scenes supportbench_core nlohmann_json::nlohmann_json TBB::tbb PRIVATE fmt::fmt)

add_library(supportbench_bench_views ${SUPPORTBENCH_BENCH_VIEWS_SOURCES})
add_library(supportbench::bench_views ALIAS supportbench_bench_views)
supportbench_include_root(supportbench_bench_views PUBLIC core scenes sim perception robot bench)
target_link_libraries(supportbench_bench_views PUBLIC supportbench_bench supportbench_render
  supportbench_perception PRIVATE fmt::fmt)

if(SUPPORTBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB perf_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/perf/*.cc)
  foreach(src ${perf_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(bench_${name} ${src})
    target_link_libraries(bench_${name} PRIVATE supportbench_bench_views benchmark::benchmark
      nlohmann_json::nlohmann_json)
    target_compile_definitions(bench_${name} PRIVATE
      SUPPORTBENCH_BUNDLED_SCENES_DIR="${SUPPORTBENCH_BUNDLED_SCENES_DIR}")
  endforeach()
endif()
