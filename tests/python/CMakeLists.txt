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
  "SUPPORTBENCH_CLI=$<TARGET_FILE:supportbench>"
  "SUPPORTBENCH_BUILD_DIR=${CMAKE_BINARY_DIR}")
# The sanitizer build: python3 is not instrumented, so the ASan runtime our modules need must be
# the first library the interpreter loads, and libstdc++ comes with it (LD_PRELOAD; why:
# SUPPORTBENCH_ASAN_PRELOAD in the top-level CMakeLists.txt). Leak checking is off for the
# interpreter: CPython and numpy do not free what they allocate for the life of the
# interpreter (`import numpy` alone leaves 218 blocks, 206 kB), and a suppression naming
# python3 would hide ours as well, since every block our bindings allocate has the
# interpreter's frames on its stack. What the bindings call is leak-checked by the C++ tests.
# The command lines the tests run (conftest.run_cli) get neither setting back
# (SUPPORTBENCH_ASAN_INTERPRETER names the suffix to take off), so they are leak-checked.
set(SB_PY_TEST_ENV_MODIFICATION "")
if(SUPPORTBENCH_ASAN)
  set(sb_py_leak_off ":detect_leaks=0")
  list(APPEND SB_PY_TEST_ENV "LD_PRELOAD=${SUPPORTBENCH_ASAN_PRELOAD}"
    "SUPPORTBENCH_ASAN_INTERPRETER=${sb_py_leak_off}")
  set(SB_PY_TEST_ENV_MODIFICATION "ASAN_OPTIONS=string_append:${sb_py_leak_off}")
endif()
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.py)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME python_${name}
    COMMAND ${SUPPORTBENCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${src}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "${SB_PY_TEST_ENV}" ENVIRONMENT_MODIFICATION "${SB_PY_TEST_ENV_MODIFICATION}")
endforeach()

add_test(NAME python_install
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_work
    -DPYTHON=${SUPPORTBENCH_PYTHON_EXECUTABLE}
    -DINSTALL_DIR=${SUPPORTBENCH_PYTHON_INSTALL_DIR}
    -DSCENE=${PROJECT_SOURCE_DIR}/scenes/bundled/fig3b.json
    -DASAN_PRELOAD=${SUPPORTBENCH_ASAN_PRELOAD}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install.cmake)
set_tests_properties(python_install PROPERTIES LABELS "python;install" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "installed supportbench: 4 edges")
