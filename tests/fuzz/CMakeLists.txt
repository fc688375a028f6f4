# Fuzz targets (<target>_fuzz.cc, each an LLVMFuzzerTestOneInput) and their seed corpora
# (corpus/<target>/, past crashes included). The normal build links each target with a
# small driver (replay_main.cc) and ctest replays its corpus as a regression test;
# tools/fuzz configures build-fuzz/ with clang and SUPPORTBENCH_FUZZ=ON to get the libFuzzer
# executables fuzz_<target> instead.
option(SUPPORTBENCH_FUZZ "Build libFuzzer targets (clang, -fsanitize=fuzzer)" OFF)
set(SUPPORTBENCH_FUZZ_TARGETS scene graph camera png pcd robot_runs flags)
foreach(target ${SUPPORTBENCH_FUZZ_TARGETS})
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzz.cc)
  # The robot-runs reader is one source of bench/, compiled in without the robot stack.
  if(target STREQUAL "robot_runs")
    list(APPEND sources ${PROJECT_SOURCE_DIR}/bench/robot_runs_io.cc
      ${PROJECT_SOURCE_DIR}/bench/robot_scoring.cc)
  endif()
  if(SUPPORTBENCH_FUZZ)
    add_executable(fuzz_${target} ${sources})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(exe fuzz_${target})
  else()
    add_executable(fuzz_replay_${target} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cc)
    add_test(NAME fuzz_corpus_${target}
      COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS fuzz)
    set(exe fuzz_replay_${target})
  endif()
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE supportbench_scenes supportbench_core
    nlohmann_json::nlohmann_json)
  # The flag parser is the command line's (tools/supportbench/flag_values.h, on CLI11).
  if(target STREQUAL "flags")
    find_package(CLI11 REQUIRED)
    target_link_libraries(${exe} PRIVATE CLI11::CLI11)
  endif()
endforeach()
