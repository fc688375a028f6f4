# One test executable per tests/robot/*_test.cc, linked against supportbench::robot.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(robot_${name} SOURCES ${src} LIBS supportbench_robot LABELS robot)
endforeach()
# The command-line test runs the built binary.
add_dependencies(robot_manipulate_cli_test supportbench)
# The KDL chain test compares with KDL's own solvers: it needs KDL's headers and library
# (supportbench::robot keeps KDL private).
find_package(orocos_kdl REQUIRED)
target_include_directories(robot_kdl_chain_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(robot_kdl_chain_test PRIVATE ${orocos_kdl_LIBRARIES})
