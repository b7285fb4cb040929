# cassie_irl: the ROS graph listens on loopback only, unless opened deliberately.
#
# ROS 1 has no authentication: whoever reaches the master or a node's XML-RPC port can publish PD
# targets, set parameters or shut nodes down. Sourcing this workspace's setup.{sh,bash,zsh} therefore
# sets, when the user has set none of ROS_IP, ROS_HOSTNAME and a non-default ROS_MASTER_URI:
#   ROS_IP=127.0.0.1                        the master, roslaunch and rospy nodes bind 127.0.0.1,
#                                           roscpp binds its TCPROS listener there, and this
#                                           package's nodes (libcassie_irl_loopback) also their XML-RPC
#   ROS_MASTER_URI=http://127.0.0.1:11311   (replacing roslaunch's hook's default localhost:11311;
#                                           a local URI on another port is kept)
# and CASSIE_IRL_LOOPBACK_LIB, the library to LD_PRELOAD into other roscpp programs (rosout,
# nodelet managers, robot_state_publisher, rosbag), whose XML-RPC server otherwise listens on all
# interfaces whatever ROS_IP says.
#
# To open the graph to other hosts: set ROS_IP (or ROS_HOSTNAME) to this host's address on that
# network before sourcing (the user's value is kept; the master URI too), or
# export CASSIE_IRL_NETWORK=open, which leaves the ROS variables as they are (and takes back the
# ones an earlier sourcing of this hook set). Nothing is printed.

if [ "${CASSIE_IRL_NETWORK:-}" = "open" ]; then
  if [ "${CASSIE_IRL_NETWORK_SET:-}" = "1" ]; then
    [ "${ROS_IP:-}" = "127.0.0.1" ] && unset ROS_IP
    [ "${ROS_MASTER_URI:-}" = "http://127.0.0.1:11311" ] && export ROS_MASTER_URI=http://localhost:11311
    unset CASSIE_IRL_NETWORK_SET
  fi
elif [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ]; then
  case "${ROS_MASTER_URI:-}" in
    "" | "http://localhost:11311" | "http://localhost:11311/")
      export ROS_IP=127.0.0.1 ROS_MASTER_URI=http://127.0.0.1:11311 CASSIE_IRL_NETWORK_SET=1
      ;;
    http://localhost:* | http://127.*)
      # a local master on a port of the user's choice: kept
      export ROS_IP=127.0.0.1 CASSIE_IRL_NETWORK_SET=1
      ;;
    *)
      # a master elsewhere, named by the user: a loopback ROS_IP would give it unreachable URIs
      ;;
  esac
fi

if [ -n "${CATKIN_ENV_HOOK_WORKSPACE:-}" ] && [ -e "$CATKIN_ENV_HOOK_WORKSPACE/lib/libcassie_irl_loopback.so" ]; then
  export CASSIE_IRL_LOOPBACK_LIB="$CATKIN_ENV_HOOK_WORKSPACE/lib/libcassie_irl_loopback.so"
fi
