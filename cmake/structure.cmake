# Issue 19, structure items 1 and 4: one stream-view factory (ROS-free, in the core), one reader
# of the nodes' ~trajectory / ~env_config / ~start_phase block, and the round-trip tests of every
# conversion in ros/conversions.h. Included from the root CMakeLists after cmake/hw_driver.cmake.
target_sources(cassie_irl_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/env/stream_view_factory.cpp)
target_sources(cassie_irl_ros PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/params.cpp)

if(CATKIN_ENABLE_TESTING)
  # every conversion between a ROS message and a core type (no roscore)
  catkin_add_gtest(test_conversions_roundtrip test/test_main.cpp test/test_conversions_roundtrip.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_conversions_roundtrip cassie_irl_ros)
endif()
