# Tests mirror the sources: tests/<folder>/<file>_test.cc for <folder>/<file>.cc.
foreach(dir core scenes sim render perception robot bench tools install)
  add_subdirectory(${dir})
endforeach()
