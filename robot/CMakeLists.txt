# supportbench::robot — the ARMAR-like bimanual robot: URDF description, KDL kinematics and IK,
# a Bullet btMultiBody with joint motors, the wrist force sensor and the median-derivative filter,
# the FCL whole-body collision checker.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
# OMPL 1.5 (libompl-dev): joint-space planning (robot/motion_planner.h). Its config gives only
# variables, and OMPL_INCLUDE_DIRS lists /usr/include itself, which as -isystem breaks
# libstdc++'s #include_next: only its own folder goes in, as SYSTEM.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)

# Where armar.urdf is found at run time (the environment variable of the same name overrides it).
set(SUPPORTBENCH_ROBOT_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE PATH
  "Directory holding armar.urdf, compiled into supportbench::robot")

file(GLOB SUPPORTBENCH_ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(supportbench_robot ${SUPPORTBENCH_ROBOT_SOURCES})
add_library(supportbench::robot ALIAS supportbench_robot)
supportbench_include_root(supportbench_robot PUBLIC core scenes sim robot)
target_include_directories(supportbench_robot PUBLIC ${urdfdom_INCLUDE_DIRS})
target_include_directories(supportbench_robot SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS}
  ${OMPL_INCLUDE_DIR})
# Only the one source that reads it carries the absolute path (ccache hits in other clones).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/robot_description.cc PROPERTIES
  COMPILE_DEFINITIONS "SUPPORTBENCH_ROBOT_DIR=\"${SUPPORTBENCH_ROBOT_DIR}\"")
target_link_libraries(supportbench_robot
  PUBLIC supportbench_sim supportbench_core PkgConfig::BULLET Eigen3::Eigen ${urdfdom_LIBRARIES}
  PRIVATE ${orocos_kdl_LIBRARIES} ${OMPL_LIBRARIES} fcl)

install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/armar.urdf DESTINATION share/supportbench/robot)
