# supportbench: validation harness for physically plausible support relations.
cmake_minimum_required(VERSION 3.22)
# C is needed: PCL's VTK pulls MPI, whose MPI_C component wants a C compiler.
project(supportbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Never -march=native: Debian's PCL is built without AVX-512 and Eigen alignment would differ.
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# The sanitizer build (`tools/test --sanitize` passes -fsanitize=address,undefined in CFLAGS,
# CXXFLAGS and LDFLAGS): SUPPORTBENCH_SANITIZED for any -fsanitize, SUPPORTBENCH_ASAN for
# AddressSanitizer.
set(SUPPORTBENCH_SANITIZED OFF)
set(SUPPORTBENCH_ASAN OFF)
if("${CMAKE_C_FLAGS} ${CMAKE_CXX_FLAGS} ${CMAKE_EXE_LINKER_FLAGS}" MATCHES "-fsanitize")
  set(SUPPORTBENCH_SANITIZED ON)
endif()
if("${CMAKE_CXX_FLAGS}" MATCHES "-fsanitize=([a-z,]*,)?address")
  set(SUPPORTBENCH_ASAN ON)
  # One Eigen heap layout per process. Eigen's headers choose how aligned_malloc and
  # aligned_free work, and they choose differently under AddressSanitizer: without it (as in
  # Debian's PCL, FCL and KDL, and in our Release build) glibc's 16-byte-aligned malloc is used
  # as is; with __SANITIZE_ADDRESS__ defined Eigen switches to its handmade scheme, which
  # over-allocates and returns malloc() + 16. Those inline functions are instantiated on both
  # sides of the library boundary and the dynamic linker picks one copy per symbol, so a
  # PointCloud filled in libpcl_segmentation through our copy of vector::_M_default_append
  # was freed by PCL's std::free at the shifted address: a real invalid free (ASan bad-free),
  # not a false report. ASan's malloc is 16-byte aligned on x86-64 like glibc's (the psABI's
  # alignof(max_align_t)), so Eigen may use it as is, as every library we link does.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # What a non-instrumented program (python3) must preload (LD_PRELOAD) to load our
  # instrumented modules: the ASan runtime, which must come first, and libstdc++. python3
  # does not link libstdc++, so without it ASan finds no __cxa_throw to forward its
  # interceptor to when it starts, and the first C++ exception aborts the process on a
  # CHECK (google/sanitizers#934, GCC PR 84428).
  set(preload "")
  foreach(lib libasan.so libstdc++.so.6)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${lib}
      OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(path "${path}" REALPATH)
    list(APPEND preload "${path}")
  endforeach()
  string(REPLACE ";" ":" SUPPORTBENCH_ASAN_PRELOAD "${preload}")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SUPPORTBENCH_BUILD_TESTS "Build the test suite" ON)
option(SUPPORTBENCH_BUILD_BENCH "Build the performance benchmarks" ON)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

# Version and commit recorded in every manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE SUPPORTBENCH_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SUPPORTBENCH_GIT_COMMIT)
  set(SUPPORTBENCH_GIT_COMMIT "unknown")
endif()
# Re-configure when a commit is made, so manifests never record a stale commit. In a linked
# worktree (git worktree add) HEAD is in the worktree's own git dir but the branch ref and
# packed-refs are in the common dir: both are watched.
execute_process(COMMAND git rev-parse --git-dir WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE SUPPORTBENCH_GIT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git rev-parse --git-common-dir WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE SUPPORTBENCH_GIT_COMMON_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git symbolic-ref -q HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE SUPPORTBENCH_GIT_REF OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(SUPPORTBENCH_GIT_DIR)
  get_filename_component(SUPPORTBENCH_GIT_DIR ${SUPPORTBENCH_GIT_DIR} ABSOLUTE BASE_DIR ${CMAKE_SOURCE_DIR})
  if(NOT SUPPORTBENCH_GIT_COMMON_DIR)
    set(SUPPORTBENCH_GIT_COMMON_DIR ${SUPPORTBENCH_GIT_DIR})
  endif()
  get_filename_component(SUPPORTBENCH_GIT_COMMON_DIR ${SUPPORTBENCH_GIT_COMMON_DIR} ABSOLUTE
    BASE_DIR ${CMAKE_SOURCE_DIR})
  foreach(f ${SUPPORTBENCH_GIT_DIR}/HEAD ${SUPPORTBENCH_GIT_DIR}/${SUPPORTBENCH_GIT_REF}
      ${SUPPORTBENCH_GIT_COMMON_DIR}/${SUPPORTBENCH_GIT_REF} ${SUPPORTBENCH_GIT_COMMON_DIR}/packed-refs)
    if(EXISTS ${f})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
    endif()
  endforeach()
endif()

# Include roots, one per target: BUILD/include_roots/TARGET holds symlinks to only the source
# folders TARGET may include from, and is TARGET's include directory in place of the project
# root, so an include against the dependency direction (a core file including "sim/...")
# does not compile. supportbench_include_root(TARGET PUBLIC|PRIVATE PATH...): PATHs are
# relative to the project root ("core", "sim/render"); PUBLIC for a library, whose users sit
# above it. Made at configure time, again only when the list changes (tests/layers checks it).
function(supportbench_include_root target scope)
  set(root ${CMAKE_BINARY_DIR}/include_roots/${target})
  set(stamp ${root}/.paths)
  string(REPLACE ";" "\n" paths "${ARGN}")
  set(old "")
  if(EXISTS ${stamp})
    file(READ ${stamp} old)
  endif()
  if(NOT old STREQUAL paths)
    file(REMOVE_RECURSE ${root})  # removes the links, never what they point to
    foreach(path ${ARGN})
      get_filename_component(parent ${root}/${path} DIRECTORY)
      file(MAKE_DIRECTORY ${parent})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${path} ${root}/${path} SYMBOLIC)
    endforeach()
    file(WRITE ${stamp} "${paths}")
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>)
endfunction()

# One helper for the ctest suite: supportbench_add_test(name SOURCES ... LIBS ... [LABELS ...]).
# Tests, like tools/, include from the whole project (tests/..., and every layer).
function(supportbench_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # gmock too: its matchers' descriptions live in libgmock, and an unoptimised or -O2 -g build
  # (the sanitizer's) emits calls to them.
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SUPPORTBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SUPPORTBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}"
    SUPPORTBENCH_BUNDLED_SCENES_DIR="${SUPPORTBENCH_BUNDLED_SCENES_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}"
    ENVIRONMENT "TEST_TMPDIR=${SUPPORTBENCH_TEST_TMPDIR}/")
endfunction()

if(SUPPORTBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # gtest's TempDir() is TEST_TMPDIR: one folder per build tree, so the fixed scratch names
  # of two suites running at once (build/ and build-asan/, or two clones) never collide.
  set(SUPPORTBENCH_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test_tmp)
  file(MAKE_DIRECTORY ${SUPPORTBENCH_TEST_TMPDIR})
endif()

# Dependencies point one way: tools -> bench -> robot -> sim -> scenes -> core (perception and
# sim/render beside sim, on scenes); each library's include root holds only what is below it.
foreach(dir core scenes sim perception robot bench)
  add_subdirectory(${dir})
endforeach()
add_subdirectory(tools)
# Python bindings (`import supportbench`), when Python 3 headers and pybind11 are present.
add_subdirectory(python)
if(SUPPORTBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
