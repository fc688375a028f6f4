# cmake -DCXX=... -DDIRS_FILE=... -DIMPLICIT=D1,D2 -DOK=HEADER -DMISSING=H1,H2 -DWORK_DIR=...
#   -P check_includes.cmake
# With the include directories listed in DIRS_FILE (one a line; the compiler's own, IMPLICIT,
# left out as CMake does), a source including OK must
# compile, and a source including each of MISSING must fail because that header is not found
# (any other failure is reported as such).
cmake_minimum_required(VERSION 3.22)  # IN_LIST
file(STRINGS ${DIRS_FILE} dirs)
list(REMOVE_DUPLICATES dirs)
string(REPLACE "," ";" implicit "${IMPLICIT}")
set(includes)
foreach(dir ${dirs})
  if(dir AND NOT dir IN_LIST implicit)
    list(APPEND includes -I${dir})
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK_DIR})

# Compiles `#include "HEADER"` (syntax only); sets RC and ERR in the caller.
function(probe header)
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${WORK_DIR}/${stem}.cc)
  file(WRITE ${source} "#include \"${header}\"\n")
  execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only ${includes} ${source}
    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  set(RC ${rc} PARENT_SCOPE)
  set(ERR "${err}" PARENT_SCOPE)
endfunction()

probe(${OK})
if(NOT RC EQUAL 0)
  message(FATAL_ERROR "${OK} should compile with these include directories but did not:\n${ERR}")
endif()
message(STATUS "ok: ${OK} compiles")
string(REPLACE "," ";" missing "${MISSING}")
foreach(header ${missing})
  probe(${header})
  if(RC EQUAL 0)
    message(FATAL_ERROR "${header} compiled: a layer above reaches it (wrong include root)")
  endif()
  string(FIND "${ERR}" "${header}: No such file or directory" at)
  if(at LESS 0)
    message(FATAL_ERROR "${header} failed, but not for want of the header:\n${ERR}")
  endif()
  message(STATUS "ok: ${header} not found, as it must not be")
endforeach()
