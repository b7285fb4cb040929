# The UDP driver (issue 13): hw::UdpRobot, a Cassie behind Agility's UDP interface as the robot
# side's RobotInterface (ROS-free: the codec of cmake/hw_udp.cmake, the estimator of
# cmake/hw_estimation.cmake, the PD law), and the cassie_udp_driver node on the robot side of
# cassie_irl_ros. Included from the root CMakeLists after the two.
add_library(cassie_irl_driver src/hw/udp_robot.cpp)
target_include_directories(cassie_irl_driver PUBLIC include)
target_link_libraries(cassie_irl_driver PUBLIC cassie_irl_hw cassie_irl_estimation)

add_library(cassie_irl_udp_driver src/ros/udp_driver.cpp)
target_link_libraries(cassie_irl_udp_driver PUBLIC cassie_irl_ros cassie_irl_driver)
add_executable(cassie_udp_driver nodes/cassie_udp_driver.cpp)
target_link_libraries(cassie_udp_driver cassie_irl_udp_driver)

install(TARGETS cassie_irl_driver cassie_irl_udp_driver cassie_udp_driver
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # the driver against the simulated robot over loopback, no ROS
  catkin_add_gtest(test_driver test/test_main.cpp test/test_udp_driver.cpp WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_driver cassie_irl_driver)
endif()
