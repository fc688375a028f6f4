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
# tools/lint/function_lengths.py over the repository: no function outside tests over 80 lines.
if(Python3_EXECUTABLE)
  add_test(NAME tools_function_lengths_test
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/function_lengths_test.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tools_function_lengths_test PROPERTIES LABELS "tools;lint" TIMEOUT 120
    ENVIRONMENT "SUPPORTBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
# tools/choose_threshold.py (the detection threshold's rule) on synthetic caches.
if(Python3_EXECUTABLE)
  add_test(NAME tools_choose_threshold_test
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/choose_threshold_test.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tools_choose_threshold_test PROPERTIES LABELS tools TIMEOUT 60
    ENVIRONMENT "SUPPORTBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
# tools/unreachable_split.py (geometry vs executor among the unreachable) on synthetic caches.
if(Python3_EXECUTABLE)
  add_test(NAME tools_unreachable_split_test
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/unreachable_split_test.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tools_unreachable_split_test PROPERTIES LABELS tools TIMEOUT 60
    ENVIRONMENT "SUPPORTBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
