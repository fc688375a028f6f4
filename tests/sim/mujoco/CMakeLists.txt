# Tests of the MuJoCo removal engine (sim/mujoco/), one executable per *_test.cc.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  supportbench_add_test(sim_mujoco_${name} SOURCES ${src}
    LIBS supportbench_sim_mujoco supportbench_sim supportbench_scenes supportbench_core
    nlohmann_json::nlohmann_json LABELS sim)
endforeach()
