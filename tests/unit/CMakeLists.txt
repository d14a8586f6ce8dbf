swarmbot_catch_test(test_core LABEL unit SOURCES test_hal.cpp test_proximity.cpp test_random.cpp)
