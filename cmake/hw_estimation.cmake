# The state estimator of the hardware path (issue 13, deliverable 3): a contact-aided invariant EKF
# on the IMU and the leg encoders, ROS-free. Included from the root CMakeLists inside the catkin
# project, after the test block.
add_library(cassie_irl_estimation
  src/estimation/leg_kinematics.cpp
  src/estimation/contact_detector.cpp
  src/estimation/contact_ekf.cpp)
target_include_directories(cassie_irl_estimation PUBLIC include)
target_link_libraries(cassie_irl_estimation PUBLIC cassie_irl_core)

# the expert walking with the estimator, errors against the simulator's truth (--help)
add_executable(eval_estimator src/apps/eval_estimator.cpp)
target_link_libraries(eval_estimator cassie_irl_estimation)

# cost per tick: propagation + correction (median, p99)
add_executable(bench_estimator bench/bench_estimator.cpp)
target_link_libraries(bench_estimator cassie_irl_estimation)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_estimation test/test_main.cpp test/test_estimation.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_estimation cassie_irl_estimation)
endif()
