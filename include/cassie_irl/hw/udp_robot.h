// A Cassie behind Agility's UDP interface (low-level mode) as the robot side's hw::RobotInterface:
// the core of the cassie_udp_driver node, free of ROS so it is tested against hw::UdpRobotSim over
// loopback exactly as it would face the robot.
//
//   read()   waits for the robot's cassie_out_t (2 kHz), drops wrong-length, stale and
//            out-of-order datagrams (hw::PacketFilter); of a burst every reading updates the
//            estimator (over the robot's ticks, counted by its sequence numbers) and the newest
//            is the state; builds
//            the 14-joint state from the drive and joint encoders through the calibration
//            (cassie_out_mapping.h), the IMU fields, and the pelvis pose and world velocity from
//            the contact-aided invariant EKF (estimation/contact_ekf.h) updated every tick.
//            Nothing within the timeout: kSilent (and a zero-torque packet announces the driver
//            every announce_period, so a robot or simulator that answers the last sender finds
//            it). A reading with a non-finite value, a joint beyond its range + margin or faster
//            than max_joint_speed: kFault.
//   write()  the PD law (pd_law.h) of the held command on the newest drive readings, clamped to
//            the motors' torque limits, sent as cassie_user_in_t with the 2-byte sequence header;
//            after a kFault reading: the damping torque; motors disabled (radio SA switch /
//            STO): zero torque.
// The CoM fields of the state, which a robot does not measure, are set to the pelvis estimate's
// (Cassie's CoM lies within a few cm of the pelvis origin); the foot wrenches carry only the
// estimator's vertical contact force.
#pragma once

#include <chrono>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>

#include "cassie_irl/estimation/contact_ekf.h"
#include "cassie_irl/hw/cassie_out_mapping.h"
#include "cassie_irl/hw/cassie_packets.h"
#include "cassie_irl/hw/robot_interface.h"
#include "cassie_irl/hw/udp_socket.h"

namespace cassie_irl::hw {

struct UdpRobotConfig {
  std::string bind_address = "127.0.0.1";   // the user computer's address (robot: 10.10.10.100)
  int bind_port = 25001;                    // 0: ephemeral (tests)
  std::string robot_address = "127.0.0.1";  // the robot's Target PC (robot: 10.10.10.3)
  int robot_port = 25000;
  int ticks_per_control_period = 60;  // a state every 60 ticks (30 ms): the policy's period
  double tick_period = 0.0005;        // s, the robot's 2 kHz
  std::string calibration;            // encoder zeros (config/hardware/calibration.yaml; "": identity)
  std::string estimator_config = "config/estimator.yaml";
  std::string model_path = "urdf/cassie.xml";  // joint ranges of the reading's range check
  double joint_range_margin = 0.3;             // rad beyond a joint's range before a reading is faulty
  double max_joint_speed = 60.0;               // rad/s beyond which a reading is faulty
  double announce_period = 0.01;               // s between zero-torque packets while the robot is silent
  double restart_silence = 0.5;                // s of silence after which the robot counts as restarted: the
                                               // estimator starts over (shorter silences keep the estimate)
};

struct UdpRobotCounters {
  std::uint64_t packets_in = 0, packets_out = 0;
  std::uint64_t wrong_length = 0, stale = 0, resyncs = 0, skipped = 0;
  std::uint64_t faulty = 0, silent = 0, announces = 0, disabled_ticks = 0, send_errors = 0;
  std::uint64_t estimator_rejected = 0;
};

class UdpRobot : public RobotInterface {
 public:
  // binds the socket, loads the calibration, the estimator and the model's joint ranges; throws
  // NetworkError / ConfigError / ModelError naming the problem and the fix
  explicit UdpRobot(const UdpRobotConfig& config, std::ostream* log = nullptr);

  ReadStatus read(double timeout_s) noexcept override;
  const sim::SensorSnapshot& sensors() const noexcept override { return snapshot_; }
  void command(const sim::MotorCommand& command) noexcept override;
  void write() noexcept override;
  int ticksPerControlPeriod() const noexcept override { return config_.ticks_per_control_period; }
  double tickPeriod() const noexcept override { return config_.tick_period; }
  bool motorsEnabled() const noexcept override { return measurement_.motors_enabled; }
  void takeLinkFigures(LinkFigures& out) override;
  void diagnostics(std::vector<std::pair<std::string, std::string>>& out) override;
  std::string describe() const override;

  const RobotMeasurement& measurement() const { return measurement_; }
  const estimation::Estimate& estimate() const { return ekf_.estimate(); }
  const MotorArray& lastTorque() const { return torque_; }
  // the estimator's update of the last reading (us; benchmarks)
  double lastEstimatorMicros() const { return estimator_us_; }
  UdpRobotCounters counters() const;
  std::uint16_t localPort() const { return socket_.localPort(); }
  // forgets the estimate: the next reading initialises it (the robot was moved or restarted)
  void resetEstimator() { ekf_.clear(); }

 private:
  // decodes the datagram in out_, checks it and updates the estimator over dt (s of robot time)
  ReadStatus takeReading(double dt) noexcept;
  bool checkReading() const noexcept;
  void fillSnapshot(double dt) noexcept;
  void send(const MotorArray& torque) noexcept;

  UdpRobotConfig config_;
  Calibration calibration_;
  UdpSocket socket_;
  Endpoint robot_;
  PacketFilter filter_{kCassieOutBytes};
  estimation::ContactEkf ekf_;
  std::array<double, model::kNumJoints> lower_{}, upper_{};
  MotorArray torque_limit_{};

  // the loop's state
  CassieOut out_{};
  PacketHeader header_{};
  RobotMeasurement measurement_{};
  sim::SensorSnapshot snapshot_{};
  sim::MotorCommand held_;
  MotorArray torque_{};
  bool fault_ = false, have_reading_ = false;
  double estimator_us_ = 0.0;
  std::uint8_t sequence_ = 0;
  std::chrono::steady_clock::time_point last_announce_{}, silent_since_{};
  bool silent_ = false;
  std::array<std::chrono::steady_clock::time_point, 256> sent_at_{};
  std::array<bool, 256> awaiting_{};
  std::array<std::uint8_t, 2048> rx_{};
  CassieUserInDatagram tx_{};

  // figures, shared with the figures' thread
  struct RobotStatus {  // the last good reading's, for /diagnostics
    bool motors_enabled = false, calibrated = false, estimator_healthy = true;
    double battery_charge = 0.0, max_drive_temperature = 0.0;
  };
  mutable std::mutex figures_mutex_;
  UdpRobotCounters counters_;
  LinkFigures window_;
  RobotStatus status_;
};

}  // namespace cassie_irl::hw
