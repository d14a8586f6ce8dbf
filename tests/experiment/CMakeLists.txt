# The experiment library's own pieces (scenario layout), without running trials (label unit).
if(NOT TARGET swarmbot::experiment)
  return()
endif()
swarmbot_catch_test(test_experiment_scenario LABEL unit SOURCES test_scenario.cpp LIBS swarmbot::experiment)
