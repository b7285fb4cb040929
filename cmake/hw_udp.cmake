# The hardware path's ROS-free UDP part (issue 13): Cassie's packet codec, a POSIX UDP socket, the
# mapping between the project's state and the packets, and the simulated robot behind the packets
# (UdpRobotSim, the cassie_udp_sim program). Included from the root CMakeLists.txt inside the
# catkin project; links the core only (no catkin_LIBRARIES), so the driver node and tools on
# either side of the wire share one codec.
add_library(cassie_irl_hw
  src/hw/cassie_packets.cpp
  src/hw/udp_socket.cpp
  src/hw/cassie_out_mapping.cpp
  src/hw/udp_robot_sim.cpp
)
target_include_directories(cassie_irl_hw PUBLIC include)
target_link_libraries(cassie_irl_hw PUBLIC cassie_irl_core)

add_executable(cassie_udp_sim src/apps/cassie_udp_sim.cpp)
target_link_libraries(cassie_udp_sim cassie_irl_hw)

# round trip over loopback against the simulated robot (median, p99)
add_executable(bench_udp bench/bench_udp.cpp)
target_link_libraries(bench_udp cassie_irl_hw)

install(TARGETS cassie_irl_hw cassie_udp_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_hw test/test_main.cpp test/test_cassie_packets.cpp test/test_udp_robot_sim.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_hw cassie_irl_hw)
endif()
