# SPDX-License-Identifier: MIT
# The `docs` target: the API reference from the headers (Doxyfile at the top of the source tree),
# written to <build>/docs/api/html/index.html. Not part of `all`. Needs Doxygen (Debian doxygen).
find_program(SWARMBOT_DOXYGEN doxygen DOC "Doxygen, for the API reference (target docs)")
# The environment that Doxyfile reads: where to write and where the generated headers are.
set(SWARMBOT_DOXYGEN_ENV
    SWARMBOT_VERSION=${PROJECT_VERSION}
    SWARMBOT_GENERATED_INCLUDE=${SWARMBOT_GENERATED_INCLUDE_DIR})
if(SWARMBOT_DOXYGEN)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/docs/api"
    COMMAND ${CMAKE_COMMAND} -E env ${SWARMBOT_DOXYGEN_ENV}
            SWARMBOT_DOXYGEN_OUTPUT=${PROJECT_BINARY_DIR}/docs/api ${SWARMBOT_DOXYGEN} Doxyfile
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "API reference: ${PROJECT_BINARY_DIR}/docs/api/html/index.html"
    VERBATIM)
else()
  add_custom_target(docs COMMAND ${CMAKE_COMMAND} -E echo "docs: doxygen not found (apt-get install doxygen)"
                         COMMAND ${CMAKE_COMMAND} -E false)
endif()
