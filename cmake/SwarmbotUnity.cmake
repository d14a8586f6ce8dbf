# SPDX-License-Identifier: MIT
# swarmbot_unity_build(<target>): compile <target>'s sources a few at a time in one translation
# unit each, which parses the heavy headers (Catch2, Eigen, the mock) once per batch instead of
# once per file. Batches of 8 leave the larger test targets two units or more for -j2. Each
# source must keep its names apart from the others' (a namespace of its own).
function(swarmbot_unity_build target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endfunction()
