// The one place that names Cassie's joints and motors and fixes their order.
//
// Everything in the project (simulation, messages, URDF checks, learners) indexes joints and
// motors through these tables; the MuJoCo and URDF models are checked against them by tests.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace cassie_irl::model {

constexpr std::size_t kNumJoints = 14;  // robot-state joints: 7 per leg
constexpr std::size_t kNumMotors = 10;  // actuated joints: 5 per leg
constexpr std::size_t kNumLegs = 2;

enum class Leg : std::size_t { kLeft = 0, kRight = 1 };

// state joints, left leg then right leg
constexpr std::array<std::string_view, kNumJoints> kJointNames = {
    "left_hip_roll",  "left_hip_yaw",  "left_hip_pitch",  "left_knee",  "left_shin",  "left_tarsus",  "left_foot",
    "right_hip_roll", "right_hip_yaw", "right_hip_pitch", "right_knee", "right_shin", "right_tarsus", "right_foot"};

// motors, left leg then right leg; a motor drives the state joint of the same name
constexpr std::array<std::string_view, kNumMotors> kMotorNames = {
    "left_hip_roll",  "left_hip_yaw",  "left_hip_pitch",  "left_knee",  "left_foot",
    "right_hip_roll", "right_hip_yaw", "right_hip_pitch", "right_knee", "right_foot"};

// kMotorToJoint[m] is the index in kJointNames of the joint motor m drives
constexpr std::array<std::size_t, kNumMotors> kMotorToJoint = {0, 1, 2, 3, 6, 7, 8, 9, 10, 13};

// passive joints of the state (springs and the rod-driven tarsus), indices in kJointNames
constexpr std::array<std::size_t, 4> kPassiveJoints = {4, 5, 11, 12};

// link (MuJoCo body / URDF link) of each state joint's child, same order as kJointNames
constexpr std::array<std::string_view, kNumJoints> kJointLinks = {
    "left_hip_roll_link", "left_hip_yaw_link", "left_hip_pitch_link", "left_knee_link",     "left_shin_link",
    "left_tarsus_link",   "left_foot_link",    "right_hip_roll_link", "right_hip_yaw_link", "right_hip_pitch_link",
    "right_knee_link",    "right_shin_link",   "right_tarsus_link",   "right_foot_link"};

constexpr std::string_view kPelvisLink = "pelvis";
constexpr std::array<std::string_view, kNumLegs> kFootSites = {"left_foot", "right_foot"};
constexpr std::array<std::string_view, kNumLegs> kFootLinks = {"left_foot_link", "right_foot_link"};

// motor data per motor (published Cassie figures): gear ratio, motor-side torque limit (N m),
// no-load speed (rpm) and the published PD gains at the joint (output) side
struct MotorSpec {
  double gear;
  double motor_torque_limit;
  double no_load_rpm;
  double kp;
  double kd;
  double outputTorqueLimit() const { return gear * motor_torque_limit; }
};

constexpr std::array<MotorSpec, 5> kLegMotorSpecs = {{
    {25.0, 4.5, 2900.0, 100.0, 10.0},  // hip roll
    {25.0, 4.5, 2900.0, 100.0, 10.0},  // hip yaw
    {16.0, 12.2, 1300.0, 88.0, 8.0},   // hip pitch
    {16.0, 12.2, 1300.0, 96.0, 9.6},   // knee
    {50.0, 0.9, 5500.0, 50.0, 5.0},    // foot
}};

constexpr const MotorSpec& motorSpec(std::size_t motor) { return kLegMotorSpecs[motor % 5]; }

// spring stiffnesses (N m/rad) of the shin and heel springs
constexpr double kShinSpringStiffness = 1500.0;
constexpr double kHeelSpringStiffness = 1250.0;

}  // namespace cassie_irl::model
