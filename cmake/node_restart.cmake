# Issue 15, deliverable 1: nodes killed and restarted inside the running realtime graph. rostest
# node_restart (test/rostest/test_node_restart.py) fits feature_attribution's model, starts
# launch/soak.launch with a roslaunch of its own and SIGKILLs reward_net, feature_attribution, the
# policy and sim_bridge in turn. Included at the end of the root CMakeLists (after the rostests
# block, which finds rostest).
if(CATKIN_ENABLE_TESTING)
  add_rostest(test/rostest/node_restart.test
    DEPENDENCIES sim_bridge policy reward_net feature_attribution analyse_reward)
  # the trainer nodes SIGKILLed inside their launch files and started again (test_trainer_restart.py)
  add_rostest(test/rostest/trainer_restart.test DEPENDENCIES sim_bridge policy sac_trainer ipmd_trainer)
endif()
