# SPDX-License-Identifier: MIT
add_executable(bench_controller bench_controller.cpp options.cpp)
target_link_libraries(bench_controller PRIVATE swarmbot::core swarmbot_programs swarmbot_atomic64)
swarmbot_warnings(bench_controller)
# The replaced global operator new/delete pair malloc and free on purpose.
target_compile_options(bench_controller PRIVATE -Wno-mismatched-new-delete)
# The same with an hsm::TransitionLog attached (the observer's cost; docs/performance.md).
add_executable(bench_controller_observed bench_controller.cpp options.cpp)
target_link_libraries(bench_controller_observed PRIVATE swarmbot::core swarmbot_programs swarmbot_atomic64)
target_compile_definitions(bench_controller_observed PRIVATE SWARMBOT_BENCH_OBSERVED)
swarmbot_warnings(bench_controller_observed)
target_compile_options(bench_controller_observed PRIVATE -Wno-mismatched-new-delete)

if(SWARMBOT_BUILD_TESTS)
  foreach(strategy IN ITEMS independent basic preemptive coordination)
    foreach(controller IN ITEMS study refined)
      add_test(NAME bench:controller:${controller}:${strategy}
               COMMAND bench_controller --strategy ${strategy} --controller ${controller} --ticks 200000 --require-zero-allocations)
      set_tests_properties(bench:controller:${controller}:${strategy} PROPERTIES LABELS bench)
    endforeach()
  endforeach()
  find_program(VALGRIND valgrind)
  if(VALGRIND)
    foreach(strategy IN ITEMS basic coordination)
      foreach(controller IN ITEMS study refined)
        add_test(NAME bench:controller_instructions:${controller}:${strategy}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/instructions_per_tick.sh $<TARGET_FILE:bench_controller> ${strategy} ${controller})
        set_tests_properties(bench:controller_instructions:${controller}:${strategy} PROPERTIES LABELS bench)
      endforeach()
    endforeach()
  endif()
endif()
