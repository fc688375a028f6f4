# Tests mirror the sources: tests/<folder>/<file>_test.cc for <folder>/<file>.cc.
foreach(dir core scenes sim render perception robot bench tools layers install fuzz soak slurm python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
