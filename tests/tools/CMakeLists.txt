# Command-line tests: run the built `supportbench` binary and check output and exit codes.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(tools_${name} SOURCES ${src}
    LIBS supportbench_scenes supportbench_core nlohmann_json::nlohmann_json LABELS tools)
  add_dependencies(tools_${name} supportbench)
  target_compile_definitions(tools_${name} PRIVATE
    SUPPORTBENCH_CLI="$<TARGET_FILE:supportbench>")
  # The sanitizer build links the dispatcher dynamically (tools/CMakeLists.txt).
  if(SUPPORTBENCH_SANITIZED)
    target_compile_definitions(tools_${name} PRIVATE SUPPORTBENCH_SANITIZED=1)
  endif()
endforeach()
# tools/setup.sh on a machine with one package missing, through PATH shims (never the real
# apt-get, never a rebuild: the build step is recorded, BUILD_DIR is the one already built).
add_test(NAME tools_setup_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(tools_setup_test PROPERTIES LABELS tools TIMEOUT 120)
# `export`: the BOP export of a 2-scene set checked by tools/bop_check.py (an independent
# reader; numpy and PIL), and the scene exports loaded by Open3D, Assimp and urdfdom's
# check_urdf (each test skips, naming the Debian package, when its tool is missing).
if(Python3_EXECUTABLE)
  add_test(NAME tools_export_cli_test
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/export_cli_test.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tools_export_cli_test PROPERTIES LABELS tools TIMEOUT 600
    ENVIRONMENT "SUPPORTBENCH_CLI=$<TARGET_FILE:supportbench>;SUPPORTBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
# A pytest file of a tools/ script as test tools_NAME: run from the build folder with the source
# tree in SUPPORTBENCH_SOURCE_DIR, under LABELS (a ;-list) and TIMEOUT seconds.
function(supportbench_add_tool_pytest name file labels timeout)
  if(NOT Python3_EXECUTABLE)
    return()
  endif()
  add_test(NAME tools_${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tools_${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout}
    ENVIRONMENT "SUPPORTBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endfunction()
# tools/lint/function_lengths.py over the repository: no function outside tests over 80 lines.
supportbench_add_tool_pytest(function_lengths_test function_lengths_test.py "tools;lint" 120)
# tools/choose_threshold.py (the detection threshold's rule) on synthetic caches.
supportbench_add_tool_pytest(choose_threshold_test choose_threshold_test.py tools 60)
# tools/unreachable_split.py (geometry vs executor among the unreachable) on synthetic caches.
supportbench_add_tool_pytest(unreachable_split_test unreachable_split_test.py tools 60)
