# SPDX-License-Identifier: MIT
# Large-sweep tests (label `cluster`), the commands of docs/cluster.md:
#   cluster.slurm     a one-node Slurm cluster started and stopped by the test: the job array of
#                     `hill_crossing --shard K/N --json` and the dependent merge job
#   cluster.parallel  the same sweep with GNU parallel
# Both compare the merged file with the unsharded run's --json (cmp). Skipped (77) without
# slurm-wlm and munge, or parallel.
if(NOT TARGET hill_crossing)
  return()
endif()
add_test(NAME cluster.slurm
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_slurm.sh" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/slurm")
add_test(NAME cluster.parallel
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_parallel.sh" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/parallel")
set_tests_properties(cluster.slurm cluster.parallel PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 240)
