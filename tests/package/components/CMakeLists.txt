# SPDX-License-Identifier: MIT
# Configure-only project of package.components: finds swarmbot with the components given.
#   -DREQUIRED_COMPONENTS=a,b  -DOPTIONAL_COMPONENTS=c  -DCMAKE_PREFIX_PATH=<prefix> (comma-separated)
# Prints "swarmbot components: <name>=<found>..." and "SWARMBOT_DBC_FILE=<path>", which the
# driver (package_test.cmake) checks.
cmake_minimum_required(VERSION 3.25)
project(swarmbot_components_check LANGUAGES CXX)
string(REPLACE "," ";" REQUIRED_COMPONENTS "${REQUIRED_COMPONENTS}")
string(REPLACE "," ";" OPTIONAL_COMPONENTS "${OPTIONAL_COMPONENTS}")
find_package(swarmbot CONFIG REQUIRED COMPONENTS ${REQUIRED_COMPONENTS} OPTIONAL_COMPONENTS ${OPTIONAL_COMPONENTS})
set(report "")
foreach(component IN LISTS REQUIRED_COMPONENTS OPTIONAL_COMPONENTS)
  if(swarmbot_${component}_FOUND AND NOT TARGET swarmbot::${component})
    message(FATAL_ERROR "component ${component} reported found but swarmbot::${component} is not a target")
  endif()
  string(APPEND report " ${component}=${swarmbot_${component}_FOUND}")
endforeach()
message(STATUS "swarmbot components:${report}")
message(STATUS "SWARMBOT_DBC_FILE=${SWARMBOT_DBC_FILE}")
