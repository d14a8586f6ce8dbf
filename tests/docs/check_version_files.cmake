# SPDX-License-Identifier: MIT
# CTest docs.version_files (cmake -P): the files that state swarmbot's version agree with the
# one source, project(swarmbot VERSION ...): CITATION.cff's `version:` and a CHANGELOG.md entry
# `## [VERSION]`. Inputs: -DSOURCE_DIR=<source tree> -DVERSION=<project version>.
file(STRINGS "${SOURCE_DIR}/CITATION.cff" cff_version REGEX "^version:")
if(NOT cff_version STREQUAL "version: ${VERSION}")
  message(FATAL_ERROR "CITATION.cff says '${cff_version}', the project is ${VERSION}")
endif()
file(STRINGS "${SOURCE_DIR}/CHANGELOG.md" entry REGEX "^## \\[${VERSION}\\]")
if(NOT entry)
  message(FATAL_ERROR "CHANGELOG.md has no entry '## [${VERSION}]'")
endif()
file(STRINGS "${SOURCE_DIR}/CITATION.cff" doi REGEX "doi: \"10.1007/s10514-010-9177-0\"")
if(NOT doi)
  message(FATAL_ERROR "CITATION.cff does not cite the study (doi 10.1007/s10514-010-9177-0)")
endif()
message(STATUS "CITATION.cff and CHANGELOG.md agree with version ${VERSION}")
