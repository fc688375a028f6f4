# supportbench::core — the extractor as a library: no Bullet, OSMesa or PCL.
find_package(fcl REQUIRED)
find_package(CGAL REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)

file(GLOB SUPPORTBENCH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(supportbench_core ${SUPPORTBENCH_CORE_SOURCES})
add_library(supportbench::core ALIAS supportbench_core)
target_include_directories(supportbench_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/supportbench>)
target_link_libraries(supportbench_core PUBLIC Eigen3::Eigen PRIVATE fcl CGAL::CGAL PkgConfig::CCD)
