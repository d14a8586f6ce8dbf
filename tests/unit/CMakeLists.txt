# SPDX-License-Identifier: MIT
swarmbot_catch_test(test_core UNITY LABEL unit SOURCES test_hal.cpp test_proximity.cpp test_random.cpp test_hsm.cpp test_hsm_edit.cpp test_hsm_observer.cpp test_hsm_paths.cpp test_states_basic.cpp test_behaviours.cpp test_states_coordination.cpp test_strategies.cpp test_study_states.cpp test_controller.cpp test_perception.cpp test_units.cpp)

# Compile-time guarantees: these sources must fail to compile, with the engine's message.
foreach(case IN ITEMS undeclared_target undeclared_edge)
  add_executable(compile_fail_${case} EXCLUDE_FROM_ALL compile_fail/${case}.cpp)
  target_link_libraries(compile_fail_${case} PRIVATE swarmbot::core)
  add_test(NAME compile_fail:${case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_fail_${case})
  set_tests_properties(compile_fail:${case} PROPERTIES LABELS unit WILL_FAIL FALSE
                       PASS_REGULAR_EXPRESSION "hsm: transition (target is not a state of this machine|is not declared)")
endforeach()
