#include "cassie_irl/hw/cassie_out_mapping.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <vector>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"

namespace cassie_irl::hw {
namespace {

// per leg: the state-joint index (within the leg) each drive reads, and the two joint encoders
constexpr std::array<std::size_t, 5> kDriveJoint = {0, 1, 2, 3, 6};  // hip roll, yaw, pitch, knee, foot
constexpr std::size_t kShin = 4, kTarsus = 5, kFoot = 6;
constexpr std::size_t kJointsPerLeg = 7;

// the drives' fixed figures the simulated robot reports (cassie-mujoco-sim reports the same
// kinds of values: a healthy status word, 48 V link, 30 deg C drives)
constexpr std::uint16_t kDriveStatusOk = 0x0637;
constexpr double kDcLinkVoltage = 48.0;
constexpr double kDriveTemperature = 30.0;
constexpr double kCellVoltageFull = 4.2, kCellVoltageEmpty = 3.3;

bool finite(double v) { return std::isfinite(v); }
template <std::size_t N>
bool finite(const std::array<double, N>& a) {
  return std::all_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); });
}

// the world's magnetic field (MuJoCo's default) in the IMU frame of orientation q = (w, x, y, z)
std::array<double, 3> magneticFieldInImu(const sim::Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double bx = 0.0, by = -0.5, bz = 0.0;
  // R^T b with R the rotation of q
  const double r00 = 1 - 2 * (y * y + z * z), r01 = 2 * (x * y - w * z), r02 = 2 * (x * z + w * y);
  const double r10 = 2 * (x * y + w * z), r11 = 1 - 2 * (x * x + z * z), r12 = 2 * (y * z - w * x);
  const double r20 = 2 * (x * z - w * y), r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y);
  return {r00 * bx + r10 * by + r20 * bz, r01 * bx + r11 * by + r21 * bz, r02 * bx + r12 * by + r22 * bz};
}

}  // namespace

bool Calibration::isIdentity() const {
  return std::all_of(joints.begin(), joints.end(),
                     [](const JointCalibration& j) { return j.offset == 0.0 && j.sign == 1.0; });
}

Calibration loadCalibration(const std::string& path, std::ostream* log) {
  Calibration c;
  if (path.empty()) return c;
  const YAML::Node root = loadYamlFile(path, "encoder calibration");
  checkKeys(root, {"joints"}, path);
  const YAML::Node joints = root["joints"];
  std::vector<std::string> names(model::kJointNames.begin(), model::kJointNames.end());
  checkKeys(joints, names, path, "joints.");
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    const std::string name(model::kJointNames[j]);
    const std::string prefix = "joints." + name + ".";
    const YAML::Node n = joints ? joints[name] : YAML::Node();
    checkKeys(n, {"offset", "sign"}, path, prefix);
    readKey(n, "offset", c.joints[j].offset, path, log, prefix);
    readKey(n, "sign", c.joints[j].sign, path, log, prefix);
    requireRange(c.joints[j].offset, -2 * M_PI, 2 * M_PI, path, prefix + "offset", "rad");
    if (c.joints[j].sign != 1.0 && c.joints[j].sign != -1.0) {
      throw ConfigError("config '" + path + "': " + prefix + "sign is " + std::to_string(c.joints[j].sign) +
                        "; it must be 1 (encoder turns with the project's joint) or -1 (against it)");
    }
  }
  return c;
}

void fillCassieOut(const sim::SensorSnapshot& s, const SimulatedRobotStatus& status, const Calibration& cal,
                   CassieOut& out) noexcept {
  PelvisOut& p = out.pelvis;
  p.target_pc.task_execution_time = status.task_execution_time;
  p.target_pc.cpu_temperature = 60.0;
  p.battery.data_good = true;
  p.battery.state_of_charge = status.battery_charge;
  const double cell = kCellVoltageEmpty + (kCellVoltageFull - kCellVoltageEmpty) * status.battery_charge;
  p.battery.voltage.fill(cell);
  p.battery.current = 0.0;
  p.battery.temperature.fill(30.0);
  p.radio.receiver_signal_good = true;
  p.radio.receiver_medulla_signal_good = true;
  p.radio.channel.fill(0.0);
  p.radio.channel[kRadioSaChannel] = status.motors_enabled ? 1.0 : -1.0;
  VectorNavOut& v = p.vector_nav;
  v.data_good = true;
  v.pressure = 101.325;
  v.temperature = 25.0;
  v.orientation = s.imu_orientation;
  v.angular_velocity = s.imu_gyro;
  v.linear_acceleration = s.imu_accelerometer;
  v.magnetic_field = magneticFieldInImu(s.imu_orientation);
  p.medulla_counter = static_cast<std::uint8_t>(s.step);
  p.vtm_temperature = 40.0;
  for (std::size_t leg = 0; leg < model::kNumLegs; ++leg) {
    LegOut& l = out.legs[leg];
    const std::size_t base = leg * kJointsPerLeg;
    for (std::size_t k = 0; k < 5; ++k) {
      const std::size_t motor = leg * 5 + k;
      const std::size_t joint = base + kDriveJoint[k];
      const model::MotorSpec& spec = model::motorSpec(motor);
      DriveOut& d = l.drives[k];
      d.status_word = kDriveStatusOk;
      d.position = cal.toEncoder(joint, s.q[joint]);
      d.velocity = cal.sign(joint) * s.qd[joint];
      d.torque = cal.sign(joint) * s.motor_torque[motor];
      d.drive_temperature = kDriveTemperature;
      d.dc_link_voltage = kDcLinkVoltage;
      d.torque_limit = spec.outputTorqueLimit();
      d.gear_ratio = spec.gear;
    }
    const std::pair<JointOut*, std::size_t> encoders[] = {
        {&l.shin_joint, kShin}, {&l.tarsus_joint, kTarsus}, {&l.foot_joint, kFoot}};
    for (const auto& [enc, k] : encoders) {
      enc->position = cal.toEncoder(base + k, s.q[base + k]);
      enc->velocity = cal.sign(base + k) * s.qd[base + k];
    }
    l.medulla_counter = static_cast<std::uint8_t>(s.step);
  }
  out.is_calibrated = status.calibrated;
  out.messages.fill(0);
}

bool toRobotMeasurement(const CassieOut& out, const Calibration& cal, RobotMeasurement& m) noexcept {
  bool ok = true;
  for (std::size_t leg = 0; leg < model::kNumLegs; ++leg) {
    const LegOut& l = out.legs[leg];
    const std::size_t base = leg * kJointsPerLeg;
    for (std::size_t k = 0; k < 5; ++k) {
      const std::size_t motor = leg * 5 + k;
      const std::size_t joint = base + kDriveJoint[k];
      const DriveOut& d = l.drives[k];
      m.q[joint] = cal.toProject(joint, d.position);
      m.qd[joint] = cal.sign(joint) * d.velocity;
      m.motor_torque[motor] = cal.sign(joint) * d.torque;
      m.drive_status[motor] = d.status_word;
      ok = ok && finite(d.position) && finite(d.velocity) && finite(d.torque);
    }
    for (const auto& [enc, k] : {std::pair{&l.shin_joint, kShin}, std::pair{&l.tarsus_joint, kTarsus}}) {
      m.q[base + k] = cal.toProject(base + k, enc->position);
      m.qd[base + k] = cal.sign(base + k) * enc->velocity;
      ok = ok && finite(enc->position) && finite(enc->velocity);
    }
    m.foot_joint_encoder[leg] = cal.toProject(base + kFoot, l.foot_joint.position);
  }
  const VectorNavOut& v = out.pelvis.vector_nav;
  m.imu_orientation = v.orientation;
  m.imu_gyro = v.angular_velocity;
  m.imu_accelerometer = v.linear_acceleration;
  m.imu_magnetometer = v.magnetic_field;
  m.imu_data_good = v.data_good;
  ok = ok && finite(v.orientation) && finite(v.angular_velocity) && finite(v.linear_acceleration);
  const RadioOut& r = out.pelvis.radio;
  m.radio = r.channel;
  // a NaN SA channel compares false: the motors read as disabled
  m.motors_enabled = radioEnablesMotors(r.channel[kRadioSaChannel]);
  m.radio_signal_good = r.receiver_signal_good && r.receiver_medulla_signal_good;
  m.calibrated = out.is_calibrated;
  const BatteryOut& b = out.pelvis.battery;
  m.battery_data_good = b.data_good;
  m.battery_charge = b.state_of_charge;
  m.battery_voltage = 0.0;
  m.battery_min_cell_voltage = b.voltage[0];
  for (double cell : b.voltage) {
    m.battery_voltage += cell;
    m.battery_min_cell_voltage = std::min(m.battery_min_cell_voltage, cell);
  }
  m.battery_current = b.current;
  m.battery_max_temperature = *std::max_element(b.temperature.begin(), b.temperature.end());
  m.max_drive_temperature = out.legs[0].drives[0].drive_temperature;
  m.min_dc_link_voltage = out.legs[0].drives[0].dc_link_voltage;
  for (const LegOut& l : out.legs) {
    for (const DriveOut& d : l.drives) {
      m.max_drive_temperature = std::max(m.max_drive_temperature, d.drive_temperature);
      m.min_dc_link_voltage = std::min(m.min_dc_link_voltage, d.dc_link_voltage);
    }
  }
  m.cpu_temperature = out.pelvis.target_pc.cpu_temperature;
  m.task_execution_time = out.pelvis.target_pc.task_execution_time;
  m.messages = out.messages;
  m.finite = ok;
  return ok;
}

void torquesToUserIn(const MotorArray& torque, const Calibration& cal, CassieUserIn& in) noexcept {
  for (std::size_t k = 0; k < model::kNumMotors; ++k) in.torque[k] = cal.motorSign(k) * torque[k];
}

MotorArray torquesFromUserIn(const CassieUserIn& in, const Calibration& cal) noexcept {
  MotorArray torque{};
  for (std::size_t k = 0; k < model::kNumMotors; ++k) torque[k] = cal.motorSign(k) * in.torque[k];
  return torque;
}

}  // namespace cassie_irl::hw
