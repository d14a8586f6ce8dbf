# SPDX-License-Identifier: MIT
# hill_crossing: the main program. Its pieces (command line, JSON/CSV/SVG/HTML outputs) are a static library so that tests can call them without running trials.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# hill_crossing_records: the run's configuration, its JSON writing and reading, and the summary
# tally; what fault_sweep shares with hill_crossing (it links this, not the whole program).
add_library(hill_crossing_records STATIC json_io.cpp run_config.cpp summary_tally.cpp)
target_include_directories(hill_crossing_records PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hill_crossing_records PUBLIC swarmbot::experiment swarmbot_programs nlohmann_json::nlohmann_json)
swarmbot_warnings(hill_crossing_records)

add_library(hill_crossing_lib STATIC
  ablate.cpp
  cli.cpp
  commands.cpp
  csv.cpp
  fsm_print.cpp
  json_scanner.cpp
  lists.cpp
  merge.cpp
  output_files.cpp
  replay_html.cpp
  replay_template.cpp
  summary_table.cpp
  svg_report.cpp
  svg_text.cpp
  sweep.cpp
  text_table.cpp
  trial_checks.cpp
  trial_list.cpp)
target_include_directories(hill_crossing_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hill_crossing_lib PUBLIC hill_crossing_records swarmbot::experiment swarmbot_programs nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(hill_crossing_lib PUBLIC Threads::Threads)
swarmbot_warnings(hill_crossing_lib)
# --json's config names the commit the build was configured from (re-run cmake to refresh it).
find_package(Git QUIET)
set(swarmbot_git_commit unknown)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" rev-parse HEAD
                  OUTPUT_VARIABLE head RESULT_VARIABLE head_rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes RESULT_VARIABLE status_rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(head_rc EQUAL 0 AND head MATCHES "^[0-9a-f]+$")
    set(swarmbot_git_commit "${head}")
    if(status_rc EQUAL 0 AND NOT changes STREQUAL "")
      string(APPEND swarmbot_git_commit "-dirty")
    endif()
  endif()
endif()
set_source_files_properties(json_io.cpp PROPERTIES COMPILE_DEFINITIONS "SWARMBOT_GIT_COMMIT=\"${swarmbot_git_commit}\"")

add_executable(hill_crossing main.cpp)
target_link_libraries(hill_crossing PRIVATE hill_crossing_lib)
swarmbot_warnings(hill_crossing)
