# cmake -P script: install the "python" component into a scratch prefix, then import the
# package from there (not from build/) with Debian's interpreter and extract one scene.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
  --component python RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
set(site ${WORK_DIR}/prefix/${INSTALL_DIR})
set(code "import supportbench as sb, sys
assert sb.__file__.startswith('${site}'), sb.__file__
g = sb.extract(sb.Scene.from_file('${SCENE}'))
print('installed supportbench:', g.num_edges, 'edges')")
# The sanitizer build (ASAN_PRELOAD set): the interpreter preloads the ASan runtime and
# libstdc++, without leak checking (CPython's own leaks at exit; tests/python/CMakeLists.txt).
set(sanitizer_env "")
if(ASAN_PRELOAD)
  set(sanitizer_env LD_PRELOAD=${ASAN_PRELOAD} "ASAN_OPTIONS=$ENV{ASAN_OPTIONS}:detect_leaks=0")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} PYTHONDONTWRITEBYTECODE=1
  ${sanitizer_env} ${PYTHON} -c "${code}" WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc)
  message(FATAL_ERROR "import from the install failed: ${rc}")
endif()
