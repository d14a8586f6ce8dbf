# SPDX-License-Identifier: MIT
# Generates swarmbot/version.hpp from the project's version (the one place it is written:
# project(swarmbot VERSION ...)) and puts it on swarmbot::core's include path. The install rules
# (SwarmbotInstall.cmake) install it beside the other headers.
set(SWARMBOT_GENERATED_INCLUDE_DIR "${PROJECT_BINARY_DIR}/generated/include")
configure_file("${CMAKE_CURRENT_LIST_DIR}/version.hpp.in"
               "${SWARMBOT_GENERATED_INCLUDE_DIR}/swarmbot/version.hpp" @ONLY)
target_include_directories(swarmbot_core INTERFACE $<BUILD_INTERFACE:${SWARMBOT_GENERATED_INCLUDE_DIR}>)
