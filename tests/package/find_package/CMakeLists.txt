# SPDX-License-Identifier: MIT
# Consumer of an installed swarmbot, found with find_package(CONFIG) in a fresh prefix.
# -DSWARMBOT_EXPECTED_PREFIX=<prefix>: fail unless swarmbot was found there (not elsewhere).
# -DEXPECTED_POINTER_SIZE=<n>: fail unless this consumer's pointers have n bytes.
# Built for the host and, with the armel toolchain, for the s-bot's 32-bit ARM (the robot runs
# the SocketCAN backend, so the backends are part of that check too; they are header-only, as
# the version file's ARCH_INDEPENDENT promises).
cmake_minimum_required(VERSION 3.25)
project(swarmbot_find_package_consumer LANGUAGES CXX)

if(EXPECTED_POINTER_SIZE AND NOT CMAKE_SIZEOF_VOID_P EQUAL EXPECTED_POINTER_SIZE)
  message(FATAL_ERROR "pointer size ${CMAKE_SIZEOF_VOID_P}, expected ${EXPECTED_POINTER_SIZE}")
endif()
# -DSWARMBOT_COMPONENTS=a,b: the components to ask for (each must become swarmbot::<name>).
string(REPLACE "," ";" SWARMBOT_COMPONENTS "${SWARMBOT_COMPONENTS}")
find_package(swarmbot 0.1 CONFIG REQUIRED COMPONENTS ${SWARMBOT_COMPONENTS})
foreach(component IN LISTS SWARMBOT_COMPONENTS)
  if(NOT TARGET swarmbot::${component})
    message(FATAL_ERROR "component ${component}: no target swarmbot::${component}")
  endif()
endforeach()
if(hal_socketcan IN_LIST SWARMBOT_COMPONENTS AND NOT EXISTS "${SWARMBOT_DBC_FILE}")
  message(FATAL_ERROR "SWARMBOT_DBC_FILE (${SWARMBOT_DBC_FILE}) does not exist")
endif()
if(SWARMBOT_EXPECTED_PREFIX)
  file(REAL_PATH "${swarmbot_DIR}" found_dir)
  file(REAL_PATH "${SWARMBOT_EXPECTED_PREFIX}" expected_prefix)
  string(FIND "${found_dir}" "${expected_prefix}/" where)
  if(NOT where EQUAL 0)
    message(FATAL_ERROR "swarmbot found in ${found_dir}, expected under ${expected_prefix}")
  endif()
endif()
message(STATUS "swarmbot ${swarmbot_VERSION} from ${swarmbot_DIR}, pointer size ${CMAKE_SIZEOF_VOID_P}")

# One translation unit that includes every installed header (the install is complete and each
# header compiles from the installed tree), then the consumer's code.
get_filename_component(prefix "${swarmbot_DIR}/../../.." ABSOLUTE)
set(header_root "${prefix}/include")
file(GLOB_RECURSE headers RELATIVE "${header_root}" "${header_root}/swarmbot/*.hpp")
# Except the experiment's JSON readers: they are for programs (they need nlohmann/json and exceptions).
list(REMOVE_ITEM headers swarmbot/experiment/json_record.hpp swarmbot/experiment/parameter_json.hpp)
if(NOT headers)
  message(FATAL_ERROR "no swarmbot headers installed under ${header_root}")
endif()
set(all_headers "// Generated: every installed swarmbot header.\n")
foreach(h IN LISTS headers)
  string(APPEND all_headers "#include <${h}>\n")
endforeach()
string(APPEND all_headers "#include \"${CMAKE_CURRENT_LIST_DIR}/../consumer_main.cpp\"\n")
file(CONFIGURE OUTPUT consumer.cpp CONTENT "${all_headers}")

add_executable(consumer "${CMAKE_CURRENT_BINARY_DIR}/consumer.cpp")
target_compile_options(consumer PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Werror)
# Every target the package exports links into the consumer.
get_directory_property(imported IMPORTED_TARGETS)
list(FILTER imported INCLUDE REGEX "^swarmbot::")
message(STATUS "swarmbot targets: ${imported}")
target_link_libraries(consumer PRIVATE ${imported})

enable_testing()
add_test(NAME consumer COMMAND consumer)
