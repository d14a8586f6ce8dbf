find_package(CLI11 CONFIG REQUIRED)
add_executable(bench_controller bench_controller.cpp)
target_link_libraries(bench_controller PRIVATE swarmbot::core CLI11::CLI11 swarmbot_atomic64)
swarmbot_warnings(bench_controller)
# The replaced global operator new/delete pair malloc and free on purpose.
target_compile_options(bench_controller PRIVATE -Wno-mismatched-new-delete)

if(SWARMBOT_BUILD_TESTS)
  foreach(strategy IN ITEMS independent basic preemptive coordination)
    add_test(NAME bench:controller:${strategy}
             COMMAND bench_controller --strategy ${strategy} --ticks 200000 --require-zero-allocations)
    set_tests_properties(bench:controller:${strategy} PROPERTIES LABELS bench)
  endforeach()
  find_program(VALGRIND valgrind)
  if(VALGRIND)
    foreach(strategy IN ITEMS basic coordination)
      add_test(NAME bench:controller_instructions:${strategy}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/instructions_per_tick.sh $<TARGET_FILE:bench_controller> ${strategy})
      set_tests_properties(bench:controller_instructions:${strategy} PROPERTIES LABELS bench)
    endforeach()
  endif()
endif()
