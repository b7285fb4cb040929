# Issue 19, structure item 2: one step type (env::ControlStep) and one ROS-free pairer
# (env::StepPairer) for the nodes (through ros/step_pairer.h) and the demonstration bag reader,
# with the test of its rules. Included from the root CMakeLists after cmake/structure.cmake.
target_sources(cassie_irl_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/env/step_pairing.cpp)

if(CATKIN_ENABLE_TESTING)
  # the pairer's rules (no roscore), and the bag reader agreeing with it on a written bag
  catkin_add_gtest(test_step_pairing test/test_main.cpp test/test_step_pairing.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_step_pairing cassie_irl_ros)
endif()
