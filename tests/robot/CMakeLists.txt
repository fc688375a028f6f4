# One test executable per tests/robot/*_test.cc, linked against supportbench::robot.
# robot_in_sim_world_test needs the scene world (supportbench::sim) and is skipped without it.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "robot_in_sim_world_test" AND NOT TARGET supportbench_sim)
    continue()
  endif()
  supportbench_add_test(robot_${name} SOURCES ${src} LIBS supportbench_robot LABELS robot)
endforeach()
# The command-line test runs the built binary.
if(TARGET robot_manipulate_cli_test)
  add_dependencies(robot_manipulate_cli_test supportbench)
endif()
