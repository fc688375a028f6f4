# Opt-in soak (label `soak`): kill-and-resume of generate, perceive and table --robot on,
# compared byte for byte with uninterrupted runs. Run: cd build && ctest -L soak
# (takes tens of minutes on 2 cores: 200 scenes with 3 views, 20 kills per command).
add_test(NAME soak_kill_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:supportbench>
    ${CMAKE_CURRENT_BINARY_DIR}/kill_resume 200 20 3 7)
set_tests_properties(soak_kill_resume PROPERTIES LABELS "opt-in;soak" TIMEOUT 7200)
