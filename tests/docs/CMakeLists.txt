# SPDX-License-Identifier: MIT
# Documentation tests (label `docs`):
#   docs.doxygen                   the API reference builds without a Doxygen warning
#   docs.doxygen_fails_on_warning  the same configuration fails on a header with a warning
#   docs.links                     every relative link (file and #heading) in README.md,
#                                  CONTRIBUTING.md, CHANGELOG.md and docs/ resolves
#   docs.links_detects_broken      the checker finds both broken links of a fixture, and only those
#   docs.index_complete            docs/index.md links every page of docs/
#   docs.version_files             CITATION.cff and CHANGELOG.md carry the project's version
find_program(SWARMBOT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(doxygen_run sh "${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME docs.doxygen
  COMMAND ${doxygen_run} "${CMAKE_CURRENT_BINARY_DIR}/api" "${SWARMBOT_GENERATED_INCLUDE_DIR}" ${PROJECT_VERSION})
add_test(NAME docs.doxygen_fails_on_warning
  COMMAND ${doxygen_run} "${CMAKE_CURRENT_BINARY_DIR}/api-warning" "${SWARMBOT_GENERATED_INCLUDE_DIR}"
          ${PROJECT_VERSION} "${CMAKE_CURRENT_SOURCE_DIR}/fixtures/doxygen_warning.hpp"
          "argument 'missing' of command @param is not found")
set_tests_properties(docs.doxygen docs.doxygen_fails_on_warning PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME docs.links COMMAND ${SWARMBOT_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/check_links.py" "${PROJECT_SOURCE_DIR}")
add_test(NAME docs.links_detects_broken
  COMMAND ${SWARMBOT_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/check_links.py" --files
          "${CMAKE_CURRENT_SOURCE_DIR}/fixtures/broken_links.md")
set_tests_properties(docs.links_detects_broken PROPERTIES PASS_REGULAR_EXPRESSION "1 files checked, 2 broken links")

add_test(NAME docs.index_complete
  COMMAND ${SWARMBOT_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/check_links.py" --index "${PROJECT_SOURCE_DIR}")

add_test(NAME docs.version_files
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_version_files.cmake")

set_tests_properties(docs.doxygen docs.doxygen_fails_on_warning docs.links docs.links_detects_broken
  docs.index_complete docs.version_files PROPERTIES LABELS docs TIMEOUT 120)

# docs.parameters_generated   docs/parameters.md is what `hill_crossing --list-parameters --format markdown` prints
# docs.refinements_generated  docs/refinements.md's table is what `--list-refinements --format markdown` prints
if(SWARMBOT_BUILD_EXAMPLES)
  set(check_generated "${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake")
  add_test(NAME docs.parameters_generated
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hill_crossing> "-DARGS=--list-parameters;--format;markdown"
            -DFILE=${PROJECT_SOURCE_DIR}/docs/parameters.md -P "${check_generated}")
  add_test(NAME docs.refinements_generated
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hill_crossing> "-DARGS=--list-refinements;--format;markdown"
            -DFILE=${PROJECT_SOURCE_DIR}/docs/refinements.md
            "-DBEGIN=<!-- begin: hill_crossing --list-refinements --format markdown -->"
            "-DEND=<!-- end: hill_crossing --list-refinements --format markdown -->" -P "${check_generated}")
  set_tests_properties(docs.parameters_generated docs.refinements_generated PROPERTIES LABELS docs TIMEOUT 60)
endif()


# docs.spdx  every source file carries an SPDX licence line
add_test(NAME docs.spdx COMMAND ${SWARMBOT_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.py" "${PROJECT_SOURCE_DIR}")
set_tests_properties(docs.spdx PROPERTIES LABELS docs TIMEOUT 60)
