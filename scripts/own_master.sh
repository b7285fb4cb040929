# Sourced by the scripts that start a graph of their own (soak.sh, record_benchmarks.sh).
# own_master SETUP ROS_HOME: sources the workspace's SETUP (catkin_ws/devel/setup.bash) without the
# caller's ROS_MASTER_URI, ROS_IP and ROS_HOSTNAME (so the graph stays on loopback), then exports
# ROS_MASTER_URI on a free 127.0.0.1 port and ROS_HOME (created); `port` holds the port.
own_master() {
  unset ROS_MASTER_URI ROS_IP ROS_HOSTNAME
  set +u
  # shellcheck disable=SC1090
  source "$1"
  set -u
  port="$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
  export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_HOME="$2"
  mkdir -p "$ROS_HOME"
}
