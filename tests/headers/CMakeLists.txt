# SPDX-License-Identifier: MIT
# One tiny translation unit per public header (label `unit`): each includes only its header,
# twice (the second inclusion proves the include guard), so every header compiles on its own.
# Headers are globbed at configure time (CONFIGURE_DEPENDS: a header added later regenerates
# the list on the next build); backends' headers are included when their target exists.
set(header_roots "${PROJECT_SOURCE_DIR}/include")
set(backend_targets "")
file(GLOB backend_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/hal/*")
foreach(dir IN LISTS backend_dirs)
  get_filename_component(backend "${dir}" NAME)
  if(TARGET swarmbot_hal_${backend} AND IS_DIRECTORY "${dir}/include")
    list(APPEND header_roots "${dir}/include")
    list(APPEND backend_targets swarmbot_hal_${backend})
  endif()
endforeach()

set(generated_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(header_sources "")
set(headers_seen "")
foreach(root IN LISTS header_roots)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE "${root}" "${root}/swarmbot/*.hpp" "${root}/swarmbot/*.h")
  foreach(header IN LISTS headers)
    list(APPEND headers_seen "${header}")
    string(MAKE_C_IDENTIFIER "${header}" id)
    set(source "${generated_dir}/${id}.cpp")
    # file(CONFIGURE) rewrites only on change, so unchanged TUs are not rebuilt.
    file(CONFIGURE OUTPUT "${source}" CONTENT "// Generated: ${header} compiles alone, and survives a second inclusion.
#include <${header}>
#include <${header}>
")
    list(APPEND header_sources "${source}")
  endforeach()
endforeach()
list(LENGTH headers_seen header_count)

add_executable(test_headers main.cpp ${header_sources})
target_link_libraries(test_headers PRIVATE swarmbot::core ${backend_targets})
target_compile_definitions(test_headers PRIVATE SWARMBOT_HEADER_COUNT=${header_count})
swarmbot_warnings(test_headers)
set_target_properties(test_headers PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests/bin")
add_test(NAME headers:self_contained COMMAND test_headers)
set_tests_properties(headers:self_contained PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "[1-9][0-9]* headers compile alone")
