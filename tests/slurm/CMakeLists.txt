# scripts/slurm/ on a real Slurm: a one-node cluster on this machine started and stopped by the test
# (root, Debian's slurm-wlm and munge: scripts/deps.sh; skipped without them outside CI).
add_test(NAME slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:mmcsim> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77)
