# The deployed policy's inference (issue 16, item 5): the float32 evaluation of control::MlpNetwork
# against the double reference, timed (bench_policy) and checked to 1e-5 (test_policy_inference).
# Included from the root CMakeLists.
add_executable(bench_policy bench/bench_policy.cpp)
target_link_libraries(bench_policy cassie_irl_core)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_policy_inference test/test_main.cpp test/test_policy_inference.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_policy_inference cassie_irl_core)
endif()
