# SPDX-License-Identifier: MIT
# Consumer that adds swarmbot's source tree with add_subdirectory().
cmake_minimum_required(VERSION 3.25)
project(swarmbot_add_subdirectory_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

if(NOT SWARMBOT_SOURCE_DIR)
  message(FATAL_ERROR "pass -DSWARMBOT_SOURCE_DIR=<swarmbot source tree>")
endif()
add_subdirectory("${SWARMBOT_SOURCE_DIR}" swarmbot)

# As a sub-project swarmbot must stay out of the way: no tests, examples or install rules.
foreach(opt IN ITEMS SWARMBOT_BUILD_TESTS SWARMBOT_BUILD_EXAMPLES SWARMBOT_INSTALL)
  if(${opt})
    message(FATAL_ERROR "${opt} is ON although swarmbot is not the top-level project")
  endif()
endforeach()
if(NOT TARGET swarmbot::core)
  message(FATAL_ERROR "swarmbot::core is not defined")
endif()

add_executable(consumer "${CMAKE_CURRENT_LIST_DIR}/../consumer_main.cpp")
target_compile_options(consumer PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(consumer PRIVATE swarmbot::core)

enable_testing()
add_test(NAME consumer COMMAND consumer)
