# SPDX-License-Identifier: MIT
# CTest docs.*_generated (cmake -P): a committed document (or the part of it between two marker
# lines) is exactly what a program prints, so the document cannot drift from the code.
# Inputs: -DPROGRAM=<exe> -DARGS=<a;b;c> -DFILE=<document>
#         [-DBEGIN=<line before the part> -DEND=<line after it>]; without markers the whole file.
execute_process(COMMAND "${PROGRAM}" ${ARGS} OUTPUT_VARIABLE printed RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} ${ARGS} exited ${rc}")
endif()
file(READ "${FILE}" committed)
if(DEFINED BEGIN)
  string(FIND "${committed}" "${BEGIN}\n" first)
  string(FIND "${committed}" "\n${END}" last)
  if(first EQUAL -1 OR last EQUAL -1 OR last LESS first)
    message(FATAL_ERROR "${FILE}: markers '${BEGIN}' ... '${END}' not found in order")
  endif()
  string(LENGTH "${BEGIN}\n" begin_length)
  math(EXPR start "${first} + ${begin_length}")
  math(EXPR length "${last} + 1 - ${start}")
  string(SUBSTRING "${committed}" ${start} ${length} committed)
endif()
if(NOT committed STREQUAL printed)
  string(REPLACE ";" " " shown "${ARGS}")
  message(FATAL_ERROR "${FILE} differs from what `hill_crossing ${shown}` prints now: "
                      "regenerate it (see the file's first line)")
endif()
message(STATUS "${FILE} matches `${ARGS}`")
