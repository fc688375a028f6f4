# Opt-in Slurm run (label `slurm`): a private single-node Slurm (munged, slurmctld, slurmd on
# this machine) runs docs/scale-out.md's array recipe over 4 shards of a 40-scene set, with
# one task requeued and one cancelled and resubmitted; the union must equal an unsharded run
# byte for byte. Needs root, slurm-wlm and munge: run tools/slurm-check (installs them).
# Skipped (exit 77) without them. About 70 s on 2 shared cores.
add_test(NAME slurm_array
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array.sh $<TARGET_FILE:supportbench>
    ${CMAKE_CURRENT_BINARY_DIR}/slurm_array 40 4 4000 6:12)
set_tests_properties(slurm_array PROPERTIES LABELS "opt-in;slurm" TIMEOUT 1800
  SKIP_RETURN_CODE 77)
