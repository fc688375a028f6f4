# supportbench::perception — depth images and camera poses back to primitive shapes:
# registration, workspace crop, table plane, segmentation (LCCP or oracle labels), RANSAC
# primitive fitting, and matching of perceived to true objects. PCL is confined to
# segmentation.cc and fitting.cc (each PCL translation unit costs ~14 s and 0.7 GB); the
# headers are PCL-free so that users of this target never compile PCL.
find_package(PCL REQUIRED COMPONENTS common io search features segmentation sample_consensus
  filters kdtree surface)

# Only the PCL component targets used, not ${PCL_LIBRARIES}: that list appends all of VTK,
# whose RenderingOpenGL2 brings glvnd's libGL onto the link line of every binary that also
# renders, and then OSMesa's gl* calls silently bind to glvnd (all-zero depth).
set(SUPPORTBENCH_PCL_LIBS pcl_common pcl_octree pcl_search pcl_kdtree pcl_features
  pcl_sample_consensus pcl_filters pcl_segmentation)

find_package(TBB REQUIRED)

file(GLOB SUPPORTBENCH_PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(supportbench_perception ${SUPPORTBENCH_PERCEPTION_SOURCES})
add_library(supportbench::perception ALIAS supportbench_perception)
# Beside sim: core and scenes only.
supportbench_include_root(supportbench_perception PUBLIC core scenes perception)
target_include_directories(supportbench_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# Images and cameras come through scenes/image_io.h: perception links no GL.
target_link_libraries(supportbench_perception PUBLIC supportbench_scenes supportbench_core
  PRIVATE ${SUPPORTBENCH_PCL_LIBS} nlohmann_json::nlohmann_json TBB::tbb)
