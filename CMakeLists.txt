cmake_minimum_required(VERSION 3.16)
project(cassie_irl CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs sensor_msgs geometry_msgs nav_msgs rosgraph_msgs visualization_msgs
  diagnostic_msgs tf2_ros message_generation nodelet pluginlib rosbag)
find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 of checkpoint files (common/files.h)
find_package(tinyxml2 REQUIRED)  # the model adapter reads and writes MJCF (model/model_adapter.h)
# the bag check decompresses chunks as rosbag_storage does (ros/bag_structure.h)
find_package(BZip2 REQUIRED)
find_library(ROSLZ4_LIBRARY roslz4 REQUIRED)

# ---------------------------------------------------------------- messages and services
add_message_files(FILES CassieState.msg PDTarget.msg BridgeStats.msg NetworkWeights.msg RewardTerms.msg
  FeatureAttribution.msg)
add_service_files(FILES ResetEpisode.srv SetTerrain.srv SetGantry.srv EvaluateReward.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

# sourcing the workspace's setup.bash keeps the graph on loopback unless opened (env-hooks/)
catkin_add_env_hooks(50.cassie_irl_network SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/env-hooks)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES cassie_irl_core cassie_irl_ros cassie_irl_ros_analysis
  CATKIN_DEPENDS roscpp std_msgs sensor_msgs geometry_msgs nav_msgs rosgraph_msgs
    visualization_msgs diagnostic_msgs tf2_ros message_runtime nodelet rosbag
)

# ---------------------------------------------------------------- ROS-free core
add_library(cassie_irl_core
  src/common/yaml_config.cpp
  src/common/provenance.cpp
  src/common/files.cpp
  src/common/checkpoint_store.cpp
  src/common/realtime.cpp
  src/model/mujoco_model.cpp
  src/model/model_adapter.cpp
  src/model/cassie_index.cpp
  src/model/loop_closure.cpp
  src/model/inverse_dynamics.cpp
  src/model/standing_pose.cpp
  src/model/urdf_model.cpp
  src/sim/motor_model.cpp
  src/sim/motor_command_limits.cpp
  src/sim/terrain.cpp
  src/sim/perturbation.cpp
  src/sim/sim_config.cpp
  src/sim/cassie_sim.cpp
  src/hw/sim_robot.cpp
  src/control/fixed_target_controller.cpp
  src/control/policy_network.cpp
  src/control/policy_controller.cpp
  src/control/controller_factory.cpp
  src/gait/gait_generator.cpp
  src/gait/cassie_ik.cpp
  src/gait/reference_trajectory.cpp
  src/env/imitation.cpp
  src/env/rollout.cpp
  src/env/robustness.cpp
  src/env/rewards.cpp
  src/env/pelvis_height.cpp
  src/env/vec_env.cpp
  src/env/pendulum.cpp
  src/rl/replay_buffer.cpp
  src/rl/reward_model.cpp
  src/rl/learn_configs.cpp
  src/control/standing_controller.cpp
  src/control/imitation_policy_controller.cpp
  src/analysis/features.cpp
  src/analysis/gait_events.cpp
  src/analysis/locomotion_metrics.cpp
)
target_include_directories(cassie_irl_core PUBLIC include ${urdfdom_INCLUDE_DIRS})
# the repository root (catkin_ws/src/cassie_irl is a folder of links to it): relative package paths
# resolve there, so results/ and new files land in the repository
get_filename_component(CASSIE_IRL_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/package.xml" REALPATH)
get_filename_component(CASSIE_IRL_ROOT "${CASSIE_IRL_ROOT}" DIRECTORY)
target_compile_definitions(cassie_irl_core PRIVATE CASSIE_IRL_SOURCE_DIR="${CASSIE_IRL_ROOT}")
target_link_libraries(cassie_irl_core PUBLIC mujoco::mujoco Eigen3::Eigen yaml-cpp ${urdfdom_LIBRARIES} Threads::Threads
  PRIVATE ZLIB::ZLIB tinyxml2::tinyxml2)

# ---------------------------------------------------------------- programs
add_executable(cassie_run src/apps/cassie_run.cpp)
target_link_libraries(cassie_run cassie_irl_core)

add_executable(make_gait src/apps/make_gait.cpp)
target_link_libraries(make_gait cassie_irl_core)

add_executable(eval_imitation src/apps/eval_imitation.cpp)
target_link_libraries(eval_imitation cassie_irl_core)

add_executable(eval_robustness src/apps/eval_robustness.cpp)
target_link_libraries(eval_robustness cassie_irl_core)

add_executable(eval_adaptation src/apps/eval_adaptation.cpp)
target_link_libraries(eval_adaptation cassie_irl_core)

add_executable(rank_reward src/apps/rank_reward.cpp)
target_link_libraries(rank_reward cassie_irl_core)

add_executable(bench_env bench/bench_env.cpp)
target_link_libraries(bench_env cassie_irl_core)

add_executable(bench_sim bench/bench_sim.cpp)
target_link_libraries(bench_sim cassie_irl_core)

# ---------------------------------------------------------------- learners (LibTorch, ROS-free)
# Torch stays in this library: each translation unit with <torch/torch.h> costs ~30 s to build
find_package(Torch REQUIRED)
add_library(cassie_irl_learn
  src/nn/networks.cpp
  src/rl/sac.cpp
  src/rl/sac_fused.cpp
  src/rl/learner.cpp
  src/rl/ipmd.cpp
  src/rl/pendulum_irl.cpp
  src/rl/imitation_irl.cpp
)
# LibTorch is private: no installed header includes it (the Torch headers of the learners live in
# src/), so the tools and nodes linking the learners build without its include path
target_include_directories(cassie_irl_learn PRIVATE src)
target_link_libraries(cassie_irl_learn PUBLIC cassie_irl_core PRIVATE ${TORCH_LIBRARIES})
# ATen's parallel_for is inline and runs serially in a translation unit built without OpenMP: the
# fused update's tasks and elementwise loops need it to use more than one of torch's threads
find_package(OpenMP REQUIRED)
target_link_libraries(cassie_irl_learn PRIVATE OpenMP::OpenMP_CXX)
# one precompiled <torch/torch.h> for the LibTorch translation units of both libraries
# (bench/bench_torch_build.sh: 335 s -> 160 s for the five of them, the header's 56 s included)
option(CASSIE_IRL_TORCH_PCH "precompile <torch/torch.h> for the learners' translation units" ON)
if(CASSIE_IRL_TORCH_PCH)
  target_precompile_headers(cassie_irl_learn PRIVATE <torch/torch.h>)
  set_source_files_properties(src/rl/learner.cpp src/rl/pendulum_irl.cpp src/rl/imitation_irl.cpp
    PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()

# reward analysis: value decomposition (VDN / QMIX) and Integrated Gradients (LibTorch)
add_library(cassie_irl_analysis
  src/analysis/value_decomposition.cpp
  src/analysis/integrated_gradients.cpp
  src/analysis/reward_analysis.cpp
  src/analysis/torch_threads.cpp
)
target_include_directories(cassie_irl_analysis PRIVATE src)
target_link_libraries(cassie_irl_analysis PUBLIC cassie_irl_core PRIVATE ${TORCH_LIBRARIES})
if(CASSIE_IRL_TORCH_PCH)
  target_precompile_headers(cassie_irl_analysis REUSE_FROM cassie_irl_learn)
  set_source_files_properties(src/analysis/reward_analysis.cpp src/analysis/torch_threads.cpp
    PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()

add_executable(bench_attribution bench/bench_attribution.cpp)
target_link_libraries(bench_attribution cassie_irl_analysis ${TORCH_LIBRARIES})  # uses LibTorch itself

add_executable(train_sac src/apps/train_sac.cpp)
target_link_libraries(train_sac cassie_irl_learn)

add_executable(ipmd_pendulum src/apps/ipmd_pendulum.cpp)
target_link_libraries(ipmd_pendulum cassie_irl_learn)

add_executable(train_ipmd src/apps/train_ipmd.cpp)
target_link_libraries(train_ipmd cassie_irl_learn)

add_executable(bench_sac bench/bench_sac.cpp)
target_link_libraries(bench_sac cassie_irl_learn ${TORCH_LIBRARIES})  # uses LibTorch itself

# ---------------------------------------------------------------- ROS graph (ros/ + nodes/)
# only these targets see ROS headers; the core above stays ROS-free
# bind() on the any-address becomes loopback while ROS_IP / ROS_HOSTNAME is loopback: roscpp's XML-RPC
# server ignores them (ros/loopback_bind.h). Every program linking cassie_irl_ros needs it directly,
# ahead of the C library, though nothing calls it: hence --no-as-needed (the linker's default drops it)
add_library(cassie_irl_loopback SHARED src/ros/loopback_bind.cpp)
target_include_directories(cassie_irl_loopback PUBLIC include)
target_link_libraries(cassie_irl_loopback PRIVATE ${CMAKE_DL_LIBS})
set(CASSIE_IRL_LOOPBACK_LINK "-Wl,--push-state,--no-as-needed" cassie_irl_loopback "-Wl,--pop-state")
add_library(cassie_irl_ros
  src/ros/conversions.cpp
  src/ros/robot_side.cpp
  src/ros/node_priority.cpp
  src/ros/sim_bridge.cpp
  src/ros/policy_node.cpp
  src/ros/demonstrations.cpp
  src/ros/bag_structure.cpp
  src/ros/wire_layout.cpp
  src/ros/reward_node.cpp
  src/ros/graph_source.cpp
  src/ros/groups_source.cpp
  src/ros/step_pairer.cpp
  src/ros/trainer_node.cpp
)
target_include_directories(cassie_irl_ros PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
target_link_libraries(cassie_irl_ros PUBLIC ${CASSIE_IRL_LOOPBACK_LINK} cassie_irl_core ${catkin_LIBRARIES}
  PRIVATE BZip2::BZip2 ${ROSLZ4_LIBRARY})
add_dependencies(cassie_irl_ros ${PROJECT_NAME}_generate_messages_cpp)

add_library(cassie_irl_nodelets src/ros/nodelets.cpp)
target_link_libraries(cassie_irl_nodelets cassie_irl_ros)

add_executable(sim_bridge nodes/sim_bridge.cpp)
target_link_libraries(sim_bridge cassie_irl_ros)
add_executable(policy nodes/policy.cpp)
target_link_libraries(policy cassie_irl_ros)
add_executable(reward_net nodes/reward_net.cpp)
target_link_libraries(reward_net cassie_irl_ros)
add_executable(sac_trainer nodes/sac_trainer.cpp)
target_link_libraries(sac_trainer cassie_irl_ros cassie_irl_learn)
add_executable(ipmd_trainer nodes/ipmd_trainer.cpp)
target_link_libraries(ipmd_trainer cassie_irl_ros cassie_irl_learn)
add_executable(read_demonstrations nodes/read_demonstrations.cpp)
target_link_libraries(read_demonstrations cassie_irl_ros)

# reward analysis on the graph: the feature_attribution node and the offline analyse_reward
# (bags); a library of its own so that LibTorch stays out of cassie_irl_ros and the other nodes
add_library(cassie_irl_ros_analysis src/ros/attribution_node.cpp)
target_link_libraries(cassie_irl_ros_analysis PUBLIC cassie_irl_ros cassie_irl_analysis)
add_dependencies(cassie_irl_ros_analysis ${PROJECT_NAME}_generate_messages_cpp)
add_executable(feature_attribution nodes/feature_attribution.cpp)
target_link_libraries(feature_attribution cassie_irl_ros_analysis)
add_executable(analyse_reward src/apps/analyse_reward.cpp)
target_link_libraries(analyse_reward cassie_irl_ros_analysis)
install(TARGETS cassie_irl_analysis cassie_irl_ros_analysis feature_attribution analyse_reward
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

add_executable(bench_graph bench/bench_graph.cpp)
target_link_libraries(bench_graph cassie_irl_ros)

install(TARGETS cassie_irl_loopback cassie_irl_ros cassie_irl_nodelets sim_bridge policy reward_net ipmd_trainer sac_trainer read_demonstrations
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY msg srv rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

install(TARGETS cassie_irl_core cassie_irl_learn cassie_run train_sac train_ipmd eval_imitation eval_robustness eval_adaptation rank_reward
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/cassie_irl/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY urdf config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------- tests (no roscore)
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core
    test/test_main.cpp
    test/test_model.cpp
    test/test_motor_model.cpp
    test/test_motor_command_limits.cpp
    test/test_terrain.cpp
    test/test_cassie_sim.cpp
    test/test_config.cpp
    test/test_gait.cpp
    test/test_env.cpp
    test/test_standing.cpp
    test/test_adaptation.cpp
    test/test_config_validation.cpp
    test/test_fuzz_regressions.cpp
    test/test_provenance.cpp
    test/test_model_adapter.cpp
    test/test_perturbation.cpp
    test/test_realtime.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_core cassie_irl_core)
  # the adaptation study runner end to end (scripts/run_study.py driving train_sac and eval_adaptation)
  catkin_add_gtest(test_study_runner test/test_main.cpp test/test_study_runner.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_study_runner yaml-cpp)
  target_compile_definitions(test_study_runner PRIVATE
    CASSIE_IRL_BIN_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")
  add_dependencies(test_study_runner train_sac eval_adaptation)
  # scripts/fault_injection.sh: train_sac under SIGKILL, SIGTERM, a full disk and ulimit -f
  catkin_add_gtest(test_fault_injection test/test_main.cpp test/test_fault_injection.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_compile_definitions(test_fault_injection PRIVATE
    CASSIE_IRL_BIN_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")
  add_dependencies(test_fault_injection train_sac eval_imitation)
  # scripts/soak.sh for two minutes: the realtime graph's rates, answers and memory (issue 15, item 4)
  catkin_add_gtest(test_soak test/test_main.cpp test/test_soak.cpp WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_soak yaml-cpp)
  add_dependencies(test_soak sim_bridge policy reward_net feature_attribution analyse_reward)
  # an installed tool reads the package files beside it (PREFIX/share/cassie_irl), not the checkout
  catkin_add_gtest(test_install_layout test/test_main.cpp test/test_install_layout.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_compile_definitions(test_install_layout PRIVATE
    CASSIE_IRL_BIN_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}"
    CASSIE_IRL_LIB_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_LIB_DESTINATION}")
  add_dependencies(test_install_layout eval_imitation cassie_irl_core)
  # scripts/torch_interop.py against LibTorch and MlpNetwork (skips without python3-torch)
  catkin_add_gtest(test_torch_interop test/test_main.cpp test/test_torch_interop.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_torch_interop cassie_irl_learn ${TORCH_LIBRARIES})
  catkin_add_gtest(test_learn
    test/test_main.cpp
    test/test_sac.cpp
    test/test_sac_fused.cpp
    test/test_ipmd.cpp
    test/test_config_validation_learn.cpp
    test/test_checkpoints.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  # test_ipmd.cpp reaches the learners' LibTorch internals (src/rl/sac_hooks.h)
  target_include_directories(test_learn PRIVATE src)
  target_link_libraries(test_learn cassie_irl_learn ${TORCH_LIBRARIES})
  catkin_add_gtest(test_analysis test/test_main.cpp test/test_analysis.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_include_directories(test_analysis PRIVATE src)  # src/analysis/integrated_gradients_torch.h
  target_link_libraries(test_analysis cassie_irl_analysis ${TORCH_LIBRARIES})
  catkin_add_gtest(test_reward_analysis test/test_main.cpp test/test_reward_analysis.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_reward_analysis cassie_irl_analysis)
endif()

# ---------------------------------------------------------------- rostests (the ROS graph)
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  set(CASSIE_IRL_ARTIFACTS ${CMAKE_BINARY_DIR}/test_artifacts)
  file(MAKE_DIRECTORY ${CASSIE_IRL_ARTIFACTS})
  foreach(t lockstep realtime policy_safety tf)
    add_rostest_gtest(test_${t} test/rostest/${t}.test test/rostest/test_${t}.cpp)
    target_link_libraries(test_${t} cassie_irl_ros ${GTEST_LIBRARIES})
    add_dependencies(test_${t} sim_bridge policy)
  endforeach()
  catkin_add_gtest(test_demonstrations test/test_main.cpp test/test_demonstrations.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_demonstrations cassie_irl_ros)
  catkin_add_gtest(test_control test/test_main.cpp test/test_control.cpp
    WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  target_link_libraries(test_control cassie_irl_core)
  # (a test binary of its own rather than add_rostest_gtest, which cannot pass launch ARGS)
  add_executable(test_demonstrations_launch EXCLUDE_FROM_ALL test/rostest/test_demonstrations_launch.cpp)
  target_include_directories(test_demonstrations_launch PRIVATE ${GTEST_INCLUDE_DIRS})
  target_link_libraries(test_demonstrations_launch cassie_irl_ros ${GTEST_LIBRARIES})
  add_dependencies(tests test_demonstrations_launch)
  add_rostest(test/rostest/demonstrations.test ARGS artifacts:=${CASSIE_IRL_ARTIFACTS}
    DEPENDENCIES test_demonstrations_launch sim_bridge policy)
  add_rostest_gtest(test_graph_source test/rostest/graph_source.test test/rostest/test_graph_source.cpp)
  target_link_libraries(test_graph_source cassie_irl_ros ${GTEST_LIBRARIES})
  add_dependencies(test_graph_source sim_bridge)
  add_rostest_gtest(test_realtime_watchdog test/rostest/realtime_watchdog.test test/rostest/test_realtime_watchdog.cpp)
  target_link_libraries(test_realtime_watchdog cassie_irl_ros ${GTEST_LIBRARIES})
  add_dependencies(test_realtime_watchdog sim_bridge)
  add_rostest_gtest(test_adaptation_graph test/rostest/adaptation.test test/rostest/test_adaptation_graph.cpp)
  target_link_libraries(test_adaptation_graph cassie_irl_ros ${GTEST_LIBRARIES})
  add_dependencies(test_adaptation_graph sim_bridge reward_net)
  add_rostest_gtest(test_reward_net test/rostest/reward_net.test test/rostest/test_reward_net.cpp)
  target_link_libraries(test_reward_net cassie_irl_ros ${GTEST_LIBRARIES})
  add_dependencies(test_reward_net sim_bridge policy reward_net)
  add_rostest_gtest(test_feature_attribution test/rostest/feature_attribution.test
    test/rostest/test_feature_attribution.cpp)
  target_link_libraries(test_feature_attribution cassie_irl_ros_analysis ${GTEST_LIBRARIES})
  add_dependencies(test_feature_attribution feature_attribution analyse_reward)
  add_rostest(test/rostest/bag.test ARGS artifacts:=${CASSIE_IRL_ARTIFACTS}
    DEPENDENCIES sim_bridge policy)
  add_rostest(test/rostest/rviz_screenshot.test ARGS artifacts:=${CASSIE_IRL_ARTIFACTS}
    DEPENDENCIES sim_bridge policy)
  # watch a shipped policy walk (launch/walk.launch), both shipped policies
  add_rostest(test/rostest/walk.test ARGS policy:=expert DEPENDENCIES sim_bridge policy)
  add_rostest(test/rostest/walk.test ARGS policy:=irl DEPENDENCIES sim_bridge policy)
  # the standard tools on every topic of the graph
  add_rostest(test/rostest/topics.test DEPENDENCIES sim_bridge policy reward_net)
  # sim_bridge's target intake (issue 20, items 7 and 12): one test binary, two launch files
  add_executable(test_target_intake test/rostest/test_target_intake.cpp)
  target_include_directories(test_target_intake PRIVATE ${GTEST_INCLUDE_DIRS})
  target_link_libraries(test_target_intake cassie_irl_ros ${GTEST_LIBRARIES})
  add_rostest(test/rostest/target_intake_lockstep.test DEPENDENCIES test_target_intake sim_bridge)
  add_rostest(test/rostest/target_intake_realtime.test DEPENDENCIES test_target_intake sim_bridge)
  # graph.launch survives a killed node (issue 20, item 8)
  add_rostest(test/rostest/respawn.test DEPENDENCIES sim_bridge policy)
  # the graph listens on loopback only after setup.bash, and opens when asked (issue 15, item 5):
  # scripts/check_loopback.sh starts its own roscore and graph.launch
  catkin_add_gtest(test_loopback test/test_main.cpp test/test_loopback.cpp WORKING_DIRECTORY ${CASSIE_IRL_ROOT})
  add_dependencies(test_loopback sim_bridge policy cassie_irl_loopback)
endif()
# ---------------------------------------------------------------- end rostests

# ---------------------------------------------------------------- the hardware path (issue 13)
# ROS-free parts each in a file of their own: the UDP packet codec, socket and the simulated robot
# behind the packets (cmake/hw_udp.cmake), the state estimator (cmake/hw_estimation.cmake); the
# driver on both (cmake/hw_driver.cmake)
include(cmake/hw_udp.cmake OPTIONAL)
include(cmake/hw_estimation.cmake OPTIONAL)
include(cmake/hw_driver.cmake)
include(cmake/bench_policy.cmake)
include(cmake/structure.cmake)

include(cmake/step_pairing.cmake)
include(cmake/node_restart.cmake)
include(cmake/actor_groups.cmake)
