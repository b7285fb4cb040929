# Issue 18: actor groups feeding one learner. rostest actor_groups (test/rostest/test_actor_groups.py):
# launch/actor_groups.launch with 3 groups on this host, one killed and respawned; and the two-host
# case over network namespaces (test/rostest/test_actor_hosts.py, skipped where namespaces cannot
# be made); and groups whose own policy nodes act with the published actor (test_actor_groups_local.py,
# acting:=local). Included at the end of the root CMakeLists (after the rostests block).
if(CATKIN_ENABLE_TESTING)
  add_rostest(test/rostest/actor_groups.test DEPENDENCIES sim_bridge sac_trainer)
  add_rostest(test/rostest/actor_hosts.test DEPENDENCIES sim_bridge sac_trainer)
  add_rostest(test/rostest/actor_groups_local.test DEPENDENCIES sim_bridge policy sac_trainer)
endif()
