# SPDX-License-Identifier: MIT
# Wrapper around the host's Catch2 package for cross builds (see ../host-packages.cmake).
set(_swarmbot_host_catch2 /usr/lib/cmake/Catch2)
include(${_swarmbot_host_catch2}/Catch2Config.cmake)
if(TARGET Catch2::Catch2)
  get_target_property(_swarmbot_catch2_includes Catch2::Catch2 INTERFACE_INCLUDE_DIRECTORIES)
  set_property(TARGET Catch2::Catch2 PROPERTY INTERFACE_INCLUDE_DIRECTORIES "")
  foreach(_dir IN LISTS _swarmbot_catch2_includes)
    # -idirafter: searched after the target's system headers, so only catch2/ is taken from it.
    set_property(TARGET Catch2::Catch2 APPEND PROPERTY INTERFACE_COMPILE_OPTIONS "SHELL:-idirafter ${_dir}")
  endforeach()
  unset(_swarmbot_catch2_includes)
endif()
# Catch.cmake (catch_discover_tests) lives next to the host's package file.
list(APPEND CMAKE_MODULE_PATH ${_swarmbot_host_catch2})
unset(_swarmbot_host_catch2)
