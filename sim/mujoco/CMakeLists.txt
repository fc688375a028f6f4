# supportbench::sim_mujoco — the MuJoCo removal engine (Debian's libmujoco-dev 2.2.2, installed
# by tools/setup.sh): a RunWorld for the ground truth of supportbench::sim. Its own target so
# that supportbench::sim, and everything that links only it, stays Bullet-only.
find_package(mujoco 2.2 REQUIRED CONFIG)

add_library(supportbench_sim_mujoco mujoco_world.cc)
add_library(supportbench::sim_mujoco ALIAS supportbench_sim_mujoco)
supportbench_include_root(supportbench_sim_mujoco PUBLIC core scenes sim)
target_link_libraries(supportbench_sim_mujoco PUBLIC supportbench_sim PRIVATE mujoco::mujoco)
