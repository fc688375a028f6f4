# Python binding tests: pytest (Debian's python3-pytest) on each tests/python/*_test.py, one
# ctest test per file, with the package from build/python and the built command line (the
# tests compare the bindings with it). Plus `cmake --install` of the package into a scratch
# prefix and an import from there.
if(NOT TARGET supportbench_python)
  return()
endif()
execute_process(COMMAND ${SUPPORTBENCH_PYTHON_EXECUTABLE} -c "import pytest, numpy"
  RESULT_VARIABLE SB_PY_TEST_DEPS OUTPUT_QUIET ERROR_QUIET)
if(NOT SB_PY_TEST_DEPS EQUAL 0)
  message(WARNING "Python binding tests skipped: ${SUPPORTBENCH_PYTHON_EXECUTABLE} lacks pytest or numpy "
    "(Debian: python3-pytest python3-numpy)")
  return()
endif()

set(SB_PY_TEST_ENV
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1"
  "SUPPORTBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "SUPPORTBENCH_CLI=$<TARGET_FILE:supportbench>")
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.py)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME python_${name}
    COMMAND ${SUPPORTBENCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${src}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "${SB_PY_TEST_ENV}")
endforeach()

add_test(NAME python_install
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_work
    -DPYTHON=${SUPPORTBENCH_PYTHON_EXECUTABLE}
    -DINSTALL_DIR=${SUPPORTBENCH_PYTHON_INSTALL_DIR}
    -DSCENE=${PROJECT_SOURCE_DIR}/scenes/bundled/fig3b.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install.cmake)
set_tests_properties(python_install PROPERTIES LABELS "python;install" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "installed supportbench: 4 edges")
