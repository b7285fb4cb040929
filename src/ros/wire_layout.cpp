#include "cassie_irl/ros/wire_layout.h"

#include <cstring>
#include <initializer_list>

namespace cassie_irl::graph {
namespace {

// one field of a ROS 1 wire layout: `bytes` of fixed data, a string (uint32 length + bytes), or
// a variable-length array (uint32 count + count elements of `bytes` each)
struct Piece {
  enum Kind { kFixed, kString, kArray } kind;
  std::uint32_t bytes;
  const char* name;
};

std::string walk(const char* type, std::initializer_list<Piece> layout, const std::uint8_t* data, std::size_t size) {
  std::size_t at = 0;
  auto past = [&](const Piece& p, const std::string& what) {
    return std::string(type) + " field " + p.name + " at byte " + std::to_string(at) + " of " + std::to_string(size) +
           ": " + what + " (a damaged or foreign message)";
  };
  for (const Piece& p : layout) {
    std::uint64_t need = p.bytes;
    if (p.kind != Piece::kFixed) {
      if (size - at < 4) return past(p, "the length prefix is cut off");
      std::uint32_t n = 0;
      std::memcpy(&n, data + at, 4);  // little-endian on the wire, as on every host ROS 1 runs on
      at += 4;
      need = static_cast<std::uint64_t>(n) * (p.kind == Piece::kString ? 1u : p.bytes);
      if (need > size - at) {
        return past(p, "the length prefix says " + std::to_string(n) +
                           (p.kind == Piece::kString ? " bytes" : " elements") + " (" + std::to_string(need) +
                           " bytes) but " + std::to_string(size - at) + " remain");
      }
    } else if (need > size - at) {
      return past(p, "the message ends " + std::to_string(need - (size - at)) + " bytes early");
    }
    at += static_cast<std::size_t>(need);
  }
  if (at != size) {
    return std::string(type) + ": " + std::to_string(size - at) + " bytes left over after the last field (" +
           std::to_string(size) + " in all; a message of another definition)";
  }
  return {};
}

// std_msgs/Header: uint32 seq, time stamp (two uint32), string frame_id
constexpr Piece kHeaderFixed{Piece::kFixed, 12, "header"};
constexpr Piece kHeaderFrame{Piece::kString, 1, "header.frame_id"};

}  // namespace

std::string cassieStateWireProblem(const std::uint8_t* data, std::size_t size) {
  return walk("CassieState",
              {kHeaderFixed,
               kHeaderFrame,
               {Piece::kFixed, 24, "episode, step, episode_time"},
               {Piece::kArray, 8, "joint_position"},
               {Piece::kArray, 8, "joint_velocity"},
               {Piece::kArray, 8, "motor_torque"},
               // Quaternion 32, two Vector3 48, Pose 56, two Vector3 48
               {Piece::kFixed, 184, "imu_orientation ... pelvis_angular_velocity"},
               {Piece::kArray, 48, "foot_wrench"},
               {Piece::kArray, 24, "foot_position"},
               {Piece::kArray, 8, "foot_touch"},
               // Point, two Vector3; on_gantry, done, done_reason
               {Piece::kFixed, 75, "com_position ... done_reason"},
               {Piece::kString, 1, "done_message"}},
              data, size);
}

std::string pdTargetWireProblem(const std::uint8_t* data, std::size_t size) {
  return walk("PDTarget",
              {kHeaderFixed,
               kHeaderFrame,
               {Piece::kFixed, 16, "episode, step"},
               {Piece::kArray, 8, "position"},
               {Piece::kArray, 8, "velocity"},
               {Piece::kArray, 8, "kp"},
               {Piece::kArray, 8, "kd"},
               {Piece::kArray, 8, "torque"},
               {Piece::kFixed, 1, "mode"}},
              data, size);
}

}  // namespace cassie_irl::graph
