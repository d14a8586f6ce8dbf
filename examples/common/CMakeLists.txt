# SPDX-License-Identifier: MIT
# swarmbot_programs: the scaffolding every program here shares (not the experiment's logic):
# output files written atomically, checked before any work; standard output checked at exit;
# names shown safely in one-line errors; the progress bar; the budget a run needs --yes beyond; parallel runs
# whose results are consumed in order (ordered_runs.hpp); the flag table every program's command
# line is (flag_table.hpp).
add_library(swarmbot_programs STATIC
  atomic_output.cpp
  comma_list.cpp
  flag_table.cpp
  output_target.cpp
  printable.cpp
  progress.cpp
  run_budget.cpp
  standard_output.cpp
  temporary_file.cpp)
target_include_directories(swarmbot_programs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# printable.cpp: the experiment's header-only printable_text() (std only), also when the experiment is not built.
target_include_directories(swarmbot_programs PRIVATE ${PROJECT_SOURCE_DIR}/experiment/include)
target_compile_features(swarmbot_programs PUBLIC cxx_std_20)
swarmbot_warnings(swarmbot_programs)
find_package(Threads REQUIRED)
target_link_libraries(swarmbot_programs PUBLIC Threads::Threads)
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(swarmbot_programs PUBLIC CLI11::CLI11)
