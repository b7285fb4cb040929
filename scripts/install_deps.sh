#!/usr/bin/env bash
# Installs, from Debian 12's own archive, everything cassie_irl needs to build, test and run.
# Idempotent: packages already present are skipped, so a second run costs a dpkg query.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config git
  # zlib: CRC-32 of checkpoint files; strace: the fault-injection test (scripts/fault_injection.sh)
  zlib1g-dev strace
  # ss: which addresses the graph listens on (scripts/check_loopback.sh, test_loopback)
  iproute2
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer and the sanitizer runtimes
  clang-14 libclang-rt-14-dev
  # the house style (.clang-format; scripts/check_format.sh in .ci/run)
  clang-format
  # ROS 1 (Debian's ros_comm 1.15 packages live under /usr; nothing to source system-wide)
  catkin libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev
  libnav-msgs-dev libros-rosgraph-msgs-dev ros-std-msgs ros-sensor-msgs ros-geometry-msgs
  ros-nav-msgs ros-rosgraph-msgs ros-message-generation ros-message-runtime
  libvisualization-msgs-dev ros-visualization-msgs
  libtf2-ros-dev liburdf-dev liburdfdom-dev librosbag-dev librostest-dev libgtest-dev
  # the bag check decompresses chunks as rosbag_storage does (ros/bag_structure.h)
  libbz2-dev libroslz4-dev
  libnodeletlib-dev libnodeletlib-tools rosout python3-roslaunch python3-rostopic
  python3-rosbag python3-rostest python3-rosnode python3-rosservice python3-rosmsg
  python3-tf2-msgs rosbash ros-robot-state-publisher rviz
  # the Python message packages of the standard messages the graph publishes: rostopic, rosbag's
  # Python API and rqt read them (test/rostest/topics.test)
  python3-sensor-msgs python3-nav-msgs python3-visualization-msgs python3-geometry-msgs
  python3-std-msgs python3-rosgraph-msgs
  # /diagnostics of the robot side (sim_bridge, cassie_udp_driver): diagnostic_msgs/DiagnosticArray
  libdiagnostic-msgs-dev ros-diagnostic-msgs python3-diagnostic-msgs
  # simulation and maths
  libmujoco-dev libqhull-dev libeigen3-dev libyaml-cpp-dev
  # MJCF reading and writing of the model adapter (Cassie models the project did not write)
  libtinyxml2-dev
  # command-line options of the apps
  libcli11-dev
  # networks: LibTorch 1.13 (CPU) on OpenBLAS
  libtorch-dev libopenblas0-openmp
  # headless rviz screenshots and report figures
  xvfb xauth imagemagick python3-matplotlib python3-numpy python3-pil python3-yaml
  # PyTorch interop (scripts/torch_interop.py and its test)
  python3-torch
  # headless Chromium: test/report/test_report.py renders scripts/make_report.py's report.html
  chromium-headless-shell
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "[install_deps] installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  sudo_cmd=""
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[install_deps] all ${#packages[@]} Debian packages present"
fi

# LibTorch uses whatever libblas.so.3 points at; the reference BLAS is ~30x slower than
# OpenBLAS. The OpenMP build is chosen because the pthread one oversubscribes with Torch's OpenMP.
openblas=/usr/lib/x86_64-linux-gnu/openblas-openmp/libblas.so.3
if [ -e "$openblas" ] && [ "$(readlink -f /etc/alternatives/libblas.so.3-x86_64-linux-gnu)" != "$openblas" ]; then
  sudo_cmd=""
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
  $sudo_cmd update-alternatives --set libblas.so.3-x86_64-linux-gnu "$openblas"
  echo "[install_deps] selected OpenBLAS (OpenMP) as libblas.so.3"
fi
