# SPDX-License-Identifier: MIT
# Closed-loop tests: controllers on the kinematic mock, through the experiment library.
if(TARGET swarmbot_experiment)
  swarmbot_catch_test(test_closed_loop LABEL integration SOURCES test_closed_loop.cpp LIBS swarmbot::experiment)
  swarmbot_catch_test(test_study_findings LABEL integration SOURCES test_study_findings.cpp LIBS swarmbot::experiment)
  swarmbot_catch_test(test_families LABEL integration SOURCES test_families.cpp LIBS swarmbot::experiment)
  swarmbot_catch_test(test_group_sizes LABEL integration SOURCES test_group_sizes.cpp LIBS swarmbot::experiment)
endif()
