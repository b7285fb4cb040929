// Between the project's state and Cassie's packets.
//
//   fillCassieOut      the simulated robot: a CassieSim SensorSnapshot -> cassie_out_t
//   toRobotMeasurement the driver: cassie_out_t -> the project's 14 joints, motor torques, IMU
//   torquesToUserIn / torquesFromUserIn   joint-side motor torques <-> cassie_user_in_t
//
// Joints: the project's 14 state joints (model::kJointNames) are, per leg, the five drives'
// positions (hip roll, yaw, pitch, knee: drive encoders; foot: the foot drive, as Agility's and
// the published controllers build the state, the foot joint encoder staying a diagnostic), then
// the shin and tarsus joint encoders. Drive positions, velocities and torques are joint side.
//
// Encoder zeros: a Calibration per joint maps the robot's encoder reading to the project's angle,
//   q = sign * (encoder - offset),   qd = sign * encoder_velocity,
// and a motor's torque with its joint's sign (tau_project = sign * tau_drive). The identity is
// the default; config/hardware/calibration.yaml documents the file.
//
// IMU (cassie-mujoco-sim, src/cassiemujoco.c cassie_sensor_data() and model/cassie.xml, commit
// 188d3d7 of the model folder / 01bdfd1 of the source): vectorNav.orientation is copied from a
// MuJoCo `framequat` sensor of the pelvis `imu` site, i.e. the site's orientation in the world
// frame as a quaternion in MuJoCo's order w, x, y, z; angularVelocity from a `gyro` and
// linearAcceleration from an `accelerometer` on the same site, both in the IMU (site) frame. A
// MuJoCo accelerometer reports the specific force, gravity included (+9.81 m/s^2 along the
// site's up axis at rest); the published controllers subtract [0, 0, 9.806] after rotating it
// into the world frame. The magnetic field comes from a `magnetometer` (MuJoCo's default field,
// world (0, -0.5, 0)). The project's SensorSnapshot uses the same three MuJoCo sensors on its imu
// site, so the mapping is a copy in both directions; a real VectorNav's frame may differ from
// the simulator's (a mounting rotation), which only a robot can tell.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "cassie_irl/hw/cassie_packets.h"
#include "cassie_irl/model/cassie_layout.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::hw {

using JointArray = sim::JointArray;  // the 14 state joints, model::kJointNames order
using MotorArray = sim::MotorArray;  // the 10 motors, model::kMotorNames order

// the radio channel of the SA switch: the motors are enabled only while it reads 1; below 1 the
// robot engages Safe Torque Off (cassie-mujoco-sim: sto = channel[8] < 1)
constexpr std::size_t kRadioSaChannel = 8;
constexpr bool radioEnablesMotors(double sa_channel) { return sa_channel >= 1.0; }

struct JointCalibration {
  double offset = 0.0;  // the encoder's reading at the project's zero (rad)
  double sign = 1.0;    // +1 or -1
};

struct Calibration {
  std::array<JointCalibration, model::kNumJoints> joints{};

  double toProject(std::size_t joint, double encoder) const {
    return joints[joint].sign * (encoder - joints[joint].offset);
  }
  double toEncoder(std::size_t joint, double q) const { return joints[joint].sign * q + joints[joint].offset; }
  double sign(std::size_t joint) const { return joints[joint].sign; }
  double motorSign(std::size_t motor) const { return joints[model::kMotorToJoint[motor]].sign; }
  bool isIdentity() const;
};

// reads the documented YAML (config/hardware/calibration.yaml): `joints:` maps joint names of
// model::kJointNames to {offset, sign}; an absent joint keeps the identity. Throws ConfigError
// naming the file and the key on a missing file, an unknown joint or key, a sign other than +-1
// or an offset outside [-2 pi, 2 pi]. An empty path gives the identity.
Calibration loadCalibration(const std::string& path, std::ostream* log = nullptr);

// what the simulated robot reports beyond the snapshot
struct SimulatedRobotStatus {
  bool motors_enabled = true;  // the SA switch: radio channel 8 = 1 when enabled, -1 when not
  bool calibrated = true;
  double battery_charge = 1.0;        // state of charge 0..1
  double task_execution_time = 2e-4;  // s, of the robot's 2 kHz task
};

// the simulated robot's cassie_out_t: drives (joint-side position/velocity of the 10 motor
// joints through the calibration, the delivered torque, the project's gear ratios and output
// torque limits), joint encoders (shin, tarsus, foot), the VectorNav from the IMU fields,
// radio (SA from status), battery, isCalibrated. Never throws.
void fillCassieOut(const sim::SensorSnapshot& s, const SimulatedRobotStatus& status, const Calibration& calibration,
                   CassieOut& out) noexcept;

// the driver's reading of one state packet, in the project's conventions
struct RobotMeasurement {
  JointArray q{};                                     // rad, the 14 state joints
  JointArray qd{};                                    // rad/s
  MotorArray motor_torque{};                          // joint-side torque the drives report (N m)
  std::array<double, 4> imu_orientation{1, 0, 0, 0};  // w, x, y, z: IMU frame in the world
  std::array<double, 3> imu_gyro{};                   // rad/s, IMU frame
  std::array<double, 3> imu_accelerometer{};          // m/s^2, specific force, IMU frame
  std::array<double, 3> imu_magnetometer{};
  bool imu_data_good = false;
  bool motors_enabled = false;  // radio channel 8 (SA) reads 1: STO released
  bool radio_signal_good = false;
  bool calibrated = false;
  std::array<double, 16> radio{};
  // diagnostics worth a stats topic
  double foot_joint_encoder[2] = {0, 0};  // the foot joint encoders (project convention), per leg
  double battery_charge = 0.0;            // 0..1
  double battery_voltage = 0.0;           // pack: sum of the 12 cells (V)
  double battery_min_cell_voltage = 0.0;  // V
  double battery_current = 0.0;           // A
  double battery_max_temperature = 0.0;   // deg C
  bool battery_data_good = false;
  double max_drive_temperature = 0.0;  // deg C over the 10 drives
  double min_dc_link_voltage = 0.0;    // V over the 10 drives
  std::array<std::uint16_t, model::kNumMotors> drive_status{};
  double cpu_temperature = 0.0;
  double task_execution_time = 0.0;
  std::array<std::int16_t, 4> messages{};
  bool finite = false;  // every value used above is finite
};

// fills m from a state packet; returns false (m.finite = false) when a joint, torque or IMU
// value is not finite, in which case a controller must not act on it. Never throws.
bool toRobotMeasurement(const CassieOut& out, const Calibration& calibration, RobotMeasurement& m) noexcept;

// joint-side torques in the project's convention -> the packet's torque field (drive
// convention through the calibration's signs), and back
void torquesToUserIn(const MotorArray& torque, const Calibration& calibration, CassieUserIn& in) noexcept;
MotorArray torquesFromUserIn(const CassieUserIn& in, const Calibration& calibration) noexcept;

}  // namespace cassie_irl::hw
