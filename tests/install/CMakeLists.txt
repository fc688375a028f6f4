# Installs supportbench::core into a scratch prefix and builds a consumer against it.
add_test(NAME install_core_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_core_consumer PROPERTIES LABELS install TIMEOUT 300
  PASS_REGULAR_EXPRESSION "table supports box")
