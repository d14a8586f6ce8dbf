# SPDX-License-Identifier: MIT
# hill_crossing: the main program. Its pieces (command line, JSON/CSV/SVG/HTML outputs,
# progress bar) are a static library so that tests can call them without running trials.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(hill_crossing_lib STATIC
  ablate.cpp
  cli.cpp
  commands.cpp
  csv.cpp
  fsm_print.cpp
  json_io.cpp
  json_scanner.cpp
  lists.cpp
  merge.cpp
  output_files.cpp
  progress.cpp
  replay_html.cpp
  replay_template.cpp
  run_config.cpp
  summary_table.cpp
  summary_tally.cpp
  svg_report.cpp
  sweep.cpp
  text_table.cpp
  trial_checks.cpp
  trial_list.cpp)
target_include_directories(hill_crossing_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hill_crossing_lib PUBLIC swarmbot::experiment swarmbot_programs CLI11::CLI11 nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(hill_crossing_lib PUBLIC Threads::Threads)
swarmbot_warnings(hill_crossing_lib)

add_executable(hill_crossing main.cpp)
target_link_libraries(hill_crossing PRIVATE hill_crossing_lib)
swarmbot_warnings(hill_crossing)
