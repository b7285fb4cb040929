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

if(CATKIN_ENABLE_TESTING)
  # the whole loop in realtime through ROS and UDP (the expert on estimated state), and with 2 %
  # loss and 1 ms (2 ticks) of extra delay each way. The expert falls in a few per cent of its 10-s
  # walks there (scripts/udp_loss_sweep.py: 1 of 40 seeds, and one CI run): a fall power-cycles the
  # simulated robot for a second walk, and the test fails when both fall
  add_rostest(test/rostest/udp_loop.test ARGS port:=25100 DEPENDENCIES cassie_udp_sim cassie_udp_driver policy)
  add_rostest(test/rostest/udp_loop.test ARGS port:=25110 loss:=0.02 delay_ticks:=2 attempts:=2
    DEPENDENCIES cassie_udp_sim cassie_udp_driver policy)
  # the robot side's command watchdog through the driver (the test binary of realtime_watchdog.test)
  add_rostest(test/rostest/udp_watchdog.test DEPENDENCIES cassie_udp_sim cassie_udp_driver test_realtime_watchdog)
endif()

# the driver loop at 2 kHz against the simulated robot: jitter, lateness, work per tick, round
# trip, estimator cost (README "Hardware path")
add_executable(bench_driver bench/bench_driver.cpp)
target_link_libraries(bench_driver cassie_irl_driver)
