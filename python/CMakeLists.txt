# Python bindings: `import supportbench` (pybind11). SUPPORTBENCH_BUILD_PYTHON is AUTO (built
# when Python 3 development headers and pybind11 are found), ON (required) or OFF.
#
# Debian's interpreter /usr/bin/python3 is the default: its dist-packages hold pybind11, numpy
# and pytest (python3-pybind11/-numpy/-pytest); a python3 earlier on PATH (pyenv, conda) has
# other headers and none of them. Pass -DPython3_EXECUTABLE=... to build for another one.
#
# The package is assembled in build/python/supportbench/ (the .py files and the extension
# modules), so PYTHONPATH=build/python imports it; `cmake --install` copies it to
# SUPPORTBENCH_PYTHON_INSTALL_DIR (component "python").
set(SUPPORTBENCH_BUILD_PYTHON AUTO CACHE STRING "Build the Python bindings: AUTO, ON or OFF")
set_property(CACHE SUPPORTBENCH_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(SUPPORTBENCH_BUILD_PYTHON STREQUAL "OFF")
  return()
endif()

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bindings")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT (Python3_FOUND AND pybind11_FOUND))
  set(why "needs Python 3 development headers (python3-dev) and pybind11 (pybind11-dev)")
  if(SUPPORTBENCH_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "SUPPORTBENCH_BUILD_PYTHON=ON, but the Python bindings ${why}")
  endif()
  message(STATUS "Python bindings skipped: ${why}")
  return()
endif()
message(STATUS "Python bindings for ${Python3_EXECUTABLE} (${Python3_VERSION})")
# The interpreter the tests run (tests/python), whichever way it was found.
set(SUPPORTBENCH_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "Python of the bindings")

set(SB_PY_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/supportbench)

# Three extension modules: _core (core + scenes: light to import), _sim (Bullet, TBB; loaded on
# the first groundtruth() call) and _cli (below). _sim and _cli use _core's types.
pybind11_add_module(supportbench_python_core MODULE NO_EXTRAS
  core_module.cc convert.cc scene_bindings.cc graph_bindings.cc image_bindings.cc)
find_package(PNG REQUIRED)  # the rgb/ reader (image_bindings.cc)
target_link_libraries(supportbench_python_core PRIVATE supportbench_scenes supportbench_core
  nlohmann_json::nlohmann_json PNG::PNG)
pybind11_add_module(supportbench_python_sim MODULE NO_EXTRAS sim_module.cc convert.cc)
target_link_libraries(supportbench_python_sim PRIVATE supportbench_sim supportbench_scenes
  supportbench_core nlohmann_json::nlohmann_json)
supportbench_include_root(supportbench_python_core PRIVATE core scenes python)
supportbench_include_root(supportbench_python_sim PRIVATE core scenes sim python)
# _cli: the command line's subcommands in-process (the pipeline functions of
# supportbench/pipeline.py), with everything supportbench-full links; loaded on first use.
pybind11_add_module(supportbench_python_cli MODULE NO_EXTRAS cli_module.cc convert.cc)
target_link_libraries(supportbench_python_cli PRIVATE supportbench_cli_core supportbench_cli
  supportbench_cli_full supportbench_bench_views)
foreach(target core sim cli)
  set_target_properties(supportbench_python_${target} PROPERTIES OUTPUT_NAME _${target}
    LIBRARY_OUTPUT_DIRECTORY ${SB_PY_PACKAGE_DIR})
endforeach()

# The pure-Python layer, copied beside the modules at build time.
file(GLOB SB_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/supportbench/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/supportbench/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/supportbench/py.typed)
set(SB_PY_COPIES)
foreach(src ${SB_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${SB_PY_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${SB_PY_PACKAGE_DIR}/${name}
    DEPENDS ${src} COMMENT "Python package: ${name}")
  list(APPEND SB_PY_COPIES ${SB_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(supportbench_python ALL DEPENDS ${SB_PY_COPIES})
add_dependencies(supportbench_python supportbench_python_core supportbench_python_sim
  supportbench_python_cli)

# Install into the interpreter's own kind of folder under the prefix: Debian's python3 looks in
# PREFIX/lib/python3.X/dist-packages for /usr/local, others in site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import sysconfig, os; print(os.path.basename(sysconfig.get_path('platlib')))"
  OUTPUT_VARIABLE SB_PY_SITE_NAME OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT SB_PY_SITE_NAME)
  set(SB_PY_SITE_NAME site-packages)
endif()
set(SUPPORTBENCH_PYTHON_INSTALL_DIR
  lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${SB_PY_SITE_NAME}
  CACHE STRING "Where `cmake --install` puts the supportbench package (relative to the prefix)")
install(TARGETS supportbench_python_core supportbench_python_sim supportbench_python_cli
  LIBRARY DESTINATION ${SUPPORTBENCH_PYTHON_INSTALL_DIR}/supportbench COMPONENT python)
install(FILES ${SB_PY_SOURCES}
  DESTINATION ${SUPPORTBENCH_PYTHON_INSTALL_DIR}/supportbench COMPONENT python)
