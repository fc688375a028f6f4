# The include roots (supportbench_include_root in the top CMakeLists.txt) hold the layers: for
# each library, a file including one of its own headers compiles with the library's include
# directories, and one including a header of a layer above it (or beside it) fails because the
# header is not found. One test per library; -fsyntax-only, so each takes a second or two.
#   TARGET|OK HEADER|HEADERS THAT MUST BE MISSING (comma-separated)
set(SB_LAYER_PROBES
  "supportbench_core|core/graph.h|scenes/scene_io.h,sim/world.h"
  "supportbench_scenes|scenes/scene_io.h|sim/world.h,perception/perceive.h"
  "supportbench_sim|sim/world.h|robot/robot_model.h,perception/perceive.h,bench/scoring.h"
  "supportbench_sim_mujoco|sim/mujoco/mujoco_world.h|robot/robot_model.h,bench/scoring.h"
  "supportbench_render|sim/render/renderer.h|sim/world.h,perception/perceive.h"
  "supportbench_perception|perception/perceive.h|sim/world.h,robot/robot_model.h"
  "supportbench_robot|robot/safe_manipulation.h|bench/scoring.h,perception/perceive.h"
  "supportbench_bench|bench/scoring.h|perception/perceive.h,tools/supportbench/command.h"
  "supportbench_bench_views|bench/views.h|tools/supportbench/command.h")
# The benchmarks (bench/perf, when built) take their fixtures from bench/perf/fixtures.h, never
# from tests/.
if(TARGET bench_extract_bench)
  list(APPEND SB_LAYER_PROBES
    "bench_extract_bench|bench/perf/fixtures.h|tests/core/test_scenes.h,tools/supportbench/command.h")
endif()
# The compiler's own include directories: left out, as CMake leaves them out of compile lines
# (-I/usr/include would break libstdc++'s #include_next).
string(REPLACE ";" "," implicit "${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}")
foreach(probe ${SB_LAYER_PROBES})
  string(REPLACE "|" ";" fields "${probe}")
  list(GET fields 0 target)
  list(GET fields 1 ok)
  list(GET fields 2 missing)
  # The target's include directories as its own sources get them (transitive), one a line.
  set(dirs_file ${CMAKE_CURRENT_BINARY_DIR}/${target}.dirs)
  file(GENERATE OUTPUT ${dirs_file}
    CONTENT "$<JOIN:$<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>,\n>\n")
  string(REPLACE "supportbench_" "" name ${target})
  add_test(NAME layers_${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DDIRS_FILE=${dirs_file}
      -DIMPLICIT=${implicit}
      -DOK=${ok} -DMISSING=${missing} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
  set_tests_properties(layers_${name} PROPERTIES LABELS tools TIMEOUT 120)
endforeach()
