# SPDX-License-Identifier: MIT
# Warnings for swarmbot's own targets (never forced on consumers of the INTERFACE targets).
function(swarmbot_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
  endif()
endfunction()
