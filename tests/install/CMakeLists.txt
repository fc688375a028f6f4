# Installs supportbench::core into a scratch prefix and builds a consumer against it, with the
# compiler and linker flags this build was configured with: the installed static library of
# the sanitizer build is instrumented, and a consumer linked without -fsanitize=address,undefined
# finds none of the __asan_*/__ubsan_* symbols it calls. They came from the environment
# (CXXFLAGS, LDFLAGS) only when ctest ran under `tools/test --sanitize`, not when run by hand.
add_test(NAME install_core_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    "-DC_FLAGS=${CMAKE_C_FLAGS}"
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_core_consumer PROPERTIES LABELS install TIMEOUT 300
  PASS_REGULAR_EXPRESSION "table supports box")
