# supportbench::core — the extractor as a library: no Bullet, OSMesa or PCL.
find_package(fcl REQUIRED)
find_package(CGAL REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
# COIN-OR Clp for the static equilibrium analysis (core/sea/): its C interface's header
# only; libClp.so.1 is loaded with dlopen when the first LP is solved, so linking the core
# does not load Clp (nor the LAPACK, BLAS and Fortran libraries it brings) at start-up.
pkg_check_modules(CLP REQUIRED clp)
find_package(Threads REQUIRED)

file(GLOB SUPPORTBENCH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/sea/*.cc)
add_library(supportbench_core ${SUPPORTBENCH_CORE_SOURCES})
add_library(supportbench::core ALIAS supportbench_core)
set_target_properties(supportbench_core PROPERTIES EXPORT_NAME core)
supportbench_include_root(supportbench_core PUBLIC core)
target_include_directories(supportbench_core PUBLIC $<INSTALL_INTERFACE:include/supportbench>)
target_link_libraries(supportbench_core PUBLIC Eigen3::Eigen PRIVATE fcl CGAL::CGAL PkgConfig::CCD
  Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(supportbench_core PRIVATE ${CLP_INCLUDE_DIRS})

# Installable, so other projects can find_package(supportbench) and link supportbench::core.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS supportbench_core EXPORT supportbenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES actions.h check.h contact_region.h contacts.h deadline.h extractor.h format.h geometry.h graph.h graph_on_scene.h
  metrics.h parallel.h scene_correspondence.h sea.h ud.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/supportbench/core)
install(EXPORT supportbenchTargets NAMESPACE supportbench::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/supportbench)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/supportbenchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/supportbenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/supportbench)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/supportbenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/supportbenchConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/supportbenchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/supportbench)

# Internal invariants (core/check.h SUPPORTBENCH_ASSERT) are checked in Release too when
# asked for: the sanitizer build (tools/test --sanitize) and the fuzz build (tools/fuzz).
option(SUPPORTBENCH_ASSERTS "Check internal invariants (SUPPORTBENCH_ASSERT) in every build" OFF)
if(SUPPORTBENCH_ASSERTS)
  target_compile_definitions(supportbench_core PUBLIC SUPPORTBENCH_ENABLE_ASSERTS=1)
endif()
