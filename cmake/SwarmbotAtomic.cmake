# SPDX-License-Identifier: MIT
# swarmbot_atomic64: an INTERFACE target for programs that use 64-bit std::atomic. On targets
# without 64-bit atomic instructions (ARMv5TE: the s-bot's XScale, Debian armel) GCC calls
# __atomic_*_8 from libatomic, so the target links it there and nothing elsewhere.
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)

set(swarmbot_atomic64_probe "
#include <atomic>
#include <cstdint>
std::atomic<std::uint64_t> counter{0};
int main() { counter.fetch_add(1); return static_cast<int>(counter.load()); }")

check_cxx_source_compiles("${swarmbot_atomic64_probe}" SWARMBOT_ATOMIC64_BUILTIN)
add_library(swarmbot_atomic64 INTERFACE)
if(NOT SWARMBOT_ATOMIC64_BUILTIN)
  cmake_push_check_state(RESET)
  set(CMAKE_REQUIRED_LIBRARIES atomic)
  check_cxx_source_compiles("${swarmbot_atomic64_probe}" SWARMBOT_ATOMIC64_WITH_LIBATOMIC)
  cmake_pop_check_state()
  if(NOT SWARMBOT_ATOMIC64_WITH_LIBATOMIC)
    message(FATAL_ERROR "64-bit std::atomic links neither as is nor with libatomic")
  endif()
  target_link_libraries(swarmbot_atomic64 INTERFACE atomic)
endif()
