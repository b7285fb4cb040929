# libFuzzer harnesses for every reader of outside data (issue 15, deliverable 2).
#
# A CMake project of its own, built with clang and -fsanitize=fuzzer,address,undefined into
# fuzz/build (scripts/fuzz.sh does it); the catkin build never sees it. The core sources are
# compiled here again, instrumented, into a static library; MuJoCo, yaml-cpp, urdfdom and the ROS
# libraries are Debian's (not instrumented: a finding inside them still shows as a crash).
#
# The ROS harnesses (message conversions, weights on a topic, the demonstration bag reader) need
# the message headers catkin generates (catkin_ws/devel/include); without them they are skipped.
cmake_minimum_required(VERSION 3.16)
project(cassie_irl_fuzz CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++-14")
endif()

get_filename_component(ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." REALPATH)

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(tinyxml2 REQUIRED)  # the model adapter (model/model_adapter.h), in the core

# every UB report is fatal (a finding), not a line in the log
set(SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-O1 -g ${SAN} -fsanitize=fuzzer-no-link -Wno-unused-parameter)

# ---------------------------------------------------------------- the core, instrumented
# the sources of cassie_irl_core as the main CMakeLists.txt lists them (so a renamed file follows)
file(READ "${ROOT}/CMakeLists.txt" MAIN_CMAKE)
string(REGEX MATCH "add_library\\(cassie_irl_core[^)]*\\)" CORE_BLOCK "${MAIN_CMAKE}")
string(REGEX MATCHALL "src/[A-Za-z0-9_/]+\\.cpp" CORE_SOURCES "${CORE_BLOCK}")
if(NOT CORE_SOURCES)
  message(FATAL_ERROR "fuzz: no add_library(cassie_irl_core ...) source list in ${ROOT}/CMakeLists.txt")
endif()
# and the ones the cmake/*.cmake parts add to it (target_sources(cassie_irl_core PRIVATE ...))
file(GLOB CMAKE_PARTS "${ROOT}/cmake/*.cmake")
foreach(part ${CMAKE_PARTS})
  file(READ "${part}" PART_TEXT)
  string(REGEX MATCHALL "target_sources\\(cassie_irl_core[^)]*\\)" PART_BLOCKS "${PART_TEXT}")
  foreach(block ${PART_BLOCKS})
    string(REGEX MATCHALL "src/[A-Za-z0-9_/]+\\.cpp" PART_SOURCES "${block}")
    list(APPEND CORE_SOURCES ${PART_SOURCES})
  endforeach()
endforeach()
list(TRANSFORM CORE_SOURCES PREPEND "${ROOT}/")
add_library(fuzz_core STATIC ${CORE_SOURCES})
target_include_directories(fuzz_core PUBLIC ${ROOT}/include ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(fuzz_core PRIVATE CASSIE_IRL_SOURCE_DIR="${ROOT}")
target_link_libraries(fuzz_core PUBLIC mujoco::mujoco Eigen3::Eigen yaml-cpp ${urdfdom_LIBRARIES}
  Threads::Threads ZLIB::ZLIB tinyxml2::tinyxml2)

# the hardware path's packet codec and mapping (cmake/hw_udp.cmake's cassie_irl_hw, the part that
# reads datagrams from the network)
add_library(fuzz_hw STATIC ${ROOT}/src/hw/cassie_packets.cpp ${ROOT}/src/hw/cassie_out_mapping.cpp)
target_link_libraries(fuzz_hw PUBLIC fuzz_core)

# ---------------------------------------------------------------- harnesses
set(CORE_HARNESSES policy_mlp reward_mlp trajectory sim_config imitation_config reward_terms
  gait_params replay_file checkpoint_manifest robustness_plan learn_config)
set(HARNESSES)
foreach(h ${CORE_HARNESSES})
  add_executable(fuzz_${h} ${h}.cpp)
  target_link_libraries(fuzz_${h} fuzz_core)
  target_link_options(fuzz_${h} PRIVATE ${SAN} -fsanitize=fuzzer)
  list(APPEND HARNESSES fuzz_${h})
endforeach()

add_executable(fuzz_cassie_packets cassie_packets.cpp)
target_link_libraries(fuzz_cassie_packets fuzz_hw)
target_link_options(fuzz_cassie_packets PRIVATE ${SAN} -fsanitize=fuzzer)
list(APPEND HARNESSES fuzz_cassie_packets)

# ---------------------------------------------------------------- ROS harnesses
set(MSG_INCLUDE "${ROOT}/catkin_ws/devel/include")
find_library(ROSCPP_SERIALIZATION roscpp_serialization)
find_library(ROSTIME rostime)
find_library(ROSCPP roscpp)
find_library(ROSBAG_STORAGE rosbag_storage)
find_library(ROSBAG rosbag)
find_library(ROSLZ4 roslz4)
find_library(BZ2 bz2)
find_library(CPP_COMMON cpp_common)
find_library(ROSCONSOLE rosconsole)
if(EXISTS "${MSG_INCLUDE}/cassie_irl/CassieState.h" AND ROSCPP_SERIALIZATION AND ROSBAG_STORAGE)
  add_library(fuzz_ros STATIC ${ROOT}/src/ros/conversions.cpp ${ROOT}/src/ros/demonstrations.cpp
    ${ROOT}/src/ros/bag_structure.cpp ${ROOT}/src/ros/step_pairer.cpp ${ROOT}/src/ros/wire_layout.cpp)
  # Debian installs pluginlib, class_loader and what they include (rosbag/bag.h needs them) one
  # folder deeper, as catkin's include list has them
  target_include_directories(fuzz_ros PUBLIC ${MSG_INCLUDE})
  foreach(d pluginlib class_loader rcpputils rcutils ament_index_cpp xmlrpcpp)
    target_include_directories(fuzz_ros PUBLIC /usr/include/${d})
  endforeach()
  target_compile_definitions(fuzz_ros PUBLIC ROSCONSOLE_BACKEND_LOG4CXX ROS_PACKAGE_NAME="cassie_irl")
  target_link_libraries(fuzz_ros PUBLIC fuzz_core ${ROSBAG} ${ROSBAG_STORAGE} ${ROSCPP}
    ${ROSCPP_SERIALIZATION} ${ROSTIME} ${ROSCONSOLE} ${CPP_COMMON} ${ROSLZ4} ${BZ2})
  foreach(h state_msg pd_target_msg reset_episode_msg network_weights demonstration_bag)
    add_executable(fuzz_${h} ${h}.cpp)
    target_link_libraries(fuzz_${h} fuzz_ros)
    target_link_options(fuzz_${h} PRIVATE ${SAN} -fsanitize=fuzzer)
    list(APPEND HARNESSES fuzz_${h})
  endforeach()
else()
  message(WARNING "fuzz: no generated message headers in ${MSG_INCLUDE} (build catkin_ws first) "
    "or no ROS libraries: the ROS harnesses are skipped")
endif()

# the seed corpora's generators write small valid files (replay, checkpoint generation)
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds fuzz_core)
target_link_options(make_seeds PRIVATE ${SAN})

file(WRITE "${CMAKE_BINARY_DIR}/harnesses.txt" "")
foreach(h ${HARNESSES})
  file(APPEND "${CMAKE_BINARY_DIR}/harnesses.txt" "${h}\n")
endforeach()
