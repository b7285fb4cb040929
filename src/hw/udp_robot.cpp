#include "cassie_irl/hw/udp_robot.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/hw/pd_law.h"
#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::hw {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t, Clock::time_point now) {
  return std::chrono::duration<double>(now - t).count();
}

std::string number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

UdpRobot::UdpRobot(const UdpRobotConfig& config, std::ostream* log)
    : config_(config),
      calibration_(loadCalibration(config.calibration.empty() ? "" : sim::resolvePath(config.calibration), log)),
      socket_(config.bind_address, static_cast<std::uint16_t>(config.bind_port)),
      robot_(Endpoint::resolve(config.robot_address, static_cast<std::uint16_t>(config.robot_port))),
      ekf_(estimation::loadEstimatorConfig(sim::resolvePath(config.estimator_config), log)) {
  if (config_.ticks_per_control_period < 1) {
    throw ConfigError("UdpRobot: ticks_per_control_period must be >= 1, not " +
                      std::to_string(config_.ticks_per_control_period));
  }
  if (!(config_.tick_period > 0.0 && config_.tick_period < 0.1)) {
    throw ConfigError("UdpRobot: tick_period must be in (0, 0.1) s, not " + number(config_.tick_period));
  }
  // the joint ranges the reading is checked against
  model::LoadedModel loaded = model::loadMjcf(sim::resolvePackagePath(config_.model_path));
  const model::CassieIndex ix = model::CassieIndex::resolve(loaded.model.get(), false);
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    const int jid = loaded.model->dof_jntid[ix.joint_dof[j]];
    if (loaded.model->jnt_limited[jid]) {
      lower_[j] = loaded.model->jnt_range[2 * jid] - config_.joint_range_margin;
      upper_[j] = loaded.model->jnt_range[2 * jid + 1] + config_.joint_range_margin;
    } else {
      lower_[j] = -2.0 * M_PI;
      upper_[j] = 2.0 * M_PI;
    }
  }
  torque_limit_ = motorTorqueLimits();
  held_ = sim::MotorCommand::damping();
  last_announce_ = Clock::now() - std::chrono::hours(1);
  if (log) {
    *log << "UdpRobot: listening on " << socket_.localEndpoint().toString() << ", robot at " << robot_.toString()
         << ", calibration " << (calibration_.isIdentity() ? "identity" : config_.calibration) << "\n";
  }
}

std::string UdpRobot::describe() const { return "Cassie at " + robot_.toString(); }

ReadStatus UdpRobot::read(double timeout_s) noexcept {
  const Clock::time_point start = Clock::now();
  const int timeout_ms = std::max(1, static_cast<int>(std::lround(timeout_s * 1e3)));
  int taken = 0;
  ReadStatus status = ReadStatus::kOk;
  // the first datagram waits; then whatever is queued. Every accepted reading of a burst goes
  // through the estimator (the IMU is integrated tick by tick); the newest is the reading
  int wait_ms = timeout_ms;
  while (true) {
    Endpoint from;
    const RecvResult r = socket_.receive(rx_.data(), rx_.size(), wait_ms, &from);
    if (r.status != RecvStatus::kOk) {
      if (taken > 0 || r.status == RecvStatus::kTimeout) break;
      // a socket error: keep waiting out the timeout
      if (secondsSince(start, Clock::now()) >= timeout_s) break;
      continue;
    }
    wait_ms = 0;
    // a datagram longer than the buffer has the wrong length: the filter refuses it by its size
    const bool had_last = filter_.hasLast();
    const std::uint8_t last = filter_.lastSequence();
    const PacketFilter::Verdict v = filter_.offer(rx_.data(), r.size);
    if (v != PacketFilter::Verdict::kAccepted || !readDatagram(rx_.data(), r.size, header_, out_)) {
      std::lock_guard<std::mutex> lock(figures_mutex_);
      ++window_.packets_dropped;
      continue;
    }
    ++taken;
    {
      const Clock::time_point now = Clock::now();
      std::lock_guard<std::mutex> lock(figures_mutex_);
      ++counters_.packets_in;
      ++window_.packets_in;
      // the robot acknowledges the last command it received: the link's round trip
      const std::uint8_t acked = header_.last_received;
      if (awaiting_[acked]) {
        awaiting_[acked] = false;
        if (window_.round_trip_us.size() < 100000) {
          window_.round_trip_us.push_back(std::chrono::duration<double, std::micro>(now - sent_at_[acked]).count());
        }
      }
    }
    // the robot's time since the previous reading: its sequence numbers count its 2 kHz ticks
    // (a lost datagram is a tick the IMU integration spans), not this computer's wall clock
    int ticks = 1;
    if (had_last && have_reading_)
      ticks = std::clamp(static_cast<int>(static_cast<std::uint8_t>(header_.sequence - last)), 1, 40);
    status = takeReading(ticks * config_.tick_period);
  }
  {
    const PacketFilter::Counters& c = filter_.counters();
    std::lock_guard<std::mutex> lock(figures_mutex_);
    counters_.wrong_length = c.wrong_length;
    counters_.stale = c.stale;
    counters_.resyncs = c.resyncs;
    counters_.skipped = c.skipped;
  }
  if (taken > 0) {
    silent_ = false;
    return status;
  }
  const Clock::time_point now = Clock::now();
  {
    std::lock_guard<std::mutex> lock(figures_mutex_);
    ++counters_.silent;
  }
  // announce the driver with a zero torque: a robot (or simulator) answering the last sender
  // then finds it; the robot's own heartbeat keeps its motors at zero meanwhile
  if (secondsSince(last_announce_, now) >= config_.announce_period) {
    last_announce_ = now;
    send(MotorArray{});
    std::lock_guard<std::mutex> lock(figures_mutex_);
    ++counters_.announces;
  }
  filter_.reset();
  // a short silence (a stalled network or process) keeps the estimate: the robot walks on, and
  // the sequence numbers of its next reading say how long; a long one means it was restarted
  if (!silent_) silent_since_ = now;
  silent_ = true;
  if (secondsSince(silent_since_, now) >= config_.restart_silence) {
    have_reading_ = false;
    ekf_.clear();
  }
  return ReadStatus::kSilent;
}

ReadStatus UdpRobot::takeReading(double dt) noexcept {
  const bool finite = toRobotMeasurement(out_, calibration_, measurement_);
  have_reading_ = true;
  fault_ = !finite || !checkReading();
  if (!measurement_.motors_enabled) {
    std::lock_guard<std::mutex> lock(figures_mutex_);
    ++counters_.disabled_ticks;
  }
  if (fault_) {
    std::lock_guard<std::mutex> lock(figures_mutex_);
    ++counters_.faulty;
    return ReadStatus::kFault;
  }
  fillSnapshot(dt);
  // the estimator on the robot's own measurements, nothing of a simulator's ground truth
  estimation::EstimatorInput in = estimation::inputFromSnapshot(snapshot_, dt);
  in.has_orientation = measurement_.imu_data_good || !ekf_.estimate().initialized;
  const Clock::time_point before = Clock::now();
  const estimation::Estimate& e = ekf_.update(in);
  estimator_us_ = std::chrono::duration<double, std::micro>(Clock::now() - before).count();
  estimation::applyEstimate(e, snapshot_);
  for (int k = 0; k < 3; ++k) {
    snapshot_.com_position[k] = snapshot_.pelvis_position[k];
    snapshot_.com_velocity[k] = snapshot_.pelvis_linear_velocity[k];
  }
  {
    std::lock_guard<std::mutex> lock(figures_mutex_);
    counters_.estimator_rejected = e.rejected_inputs;
    status_.motors_enabled = measurement_.motors_enabled;
    status_.calibrated = measurement_.calibrated;
    status_.battery_charge = measurement_.battery_charge;
    status_.max_drive_temperature = measurement_.max_drive_temperature;
    status_.estimator_healthy = e.healthy;
  }
  return ReadStatus::kOk;
}

bool UdpRobot::checkReading() const noexcept {
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    if (measurement_.q[j] < lower_[j] || measurement_.q[j] > upper_[j]) return false;
    if (std::abs(measurement_.qd[j]) > config_.max_joint_speed) return false;
  }
  double norm = 0.0;
  for (double v : measurement_.imu_orientation) norm += v * v;
  if (std::abs(norm - 1.0) > 0.1) return false;
  return true;
}

void UdpRobot::fillSnapshot(double dt) noexcept {
  snapshot_.time += dt;
  snapshot_.q = measurement_.q;
  snapshot_.qd = measurement_.qd;
  snapshot_.motor_torque = measurement_.motor_torque;
  for (int k = 0; k < 4; ++k) snapshot_.imu_orientation[k] = measurement_.imu_orientation[k];
  for (int k = 0; k < 3; ++k) {
    snapshot_.imu_gyro[k] = measurement_.imu_gyro[k];
    snapshot_.imu_accelerometer[k] = measurement_.imu_accelerometer[k];
  }
  snapshot_.on_gantry = false;
}

void UdpRobot::command(const sim::MotorCommand& command) noexcept {
  bool ok = true;
  for (std::size_t m = 0; m < model::kNumMotors; ++m) ok = ok && motorCommandUsable(command, m);
  held_ = ok ? command : sim::MotorCommand::damping();
}

void UdpRobot::write() noexcept {
  MotorArray q{}, qd{};
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    q[m] = measurement_.q[model::kMotorToJoint[m]];
    qd[m] = measurement_.qd[model::kMotorToJoint[m]];
  }
  if (!measurement_.motors_enabled) {
    torque_ = MotorArray{};  // STO: the drives are off; a command would only wind up on release
  } else if (fault_) {
    for (std::size_t m = 0; m < model::kNumMotors; ++m) {
      torque_[m] = std::clamp(dampingTorque(m, qd[m]), -torque_limit_[m], torque_limit_[m]);
    }
  } else {
    torque_ = pdTorque(held_, q, qd, torque_limit_);
  }
  send(torque_);
}

void UdpRobot::send(const MotorArray& torque) noexcept {
  CassieUserIn in;
  torquesToUserIn(torque, calibration_, in);
  PacketHeader h;
  h.sequence = ++sequence_;
  h.last_received = filter_.hasLast() ? filter_.lastSequence() : 0;
  writeDatagram(h, in, tx_);
  const SendStatus s = socket_.sendTo(tx_.data(), tx_.size(), robot_);
  std::lock_guard<std::mutex> lock(figures_mutex_);
  if (s == SendStatus::kOk) {
    ++counters_.packets_out;
    ++window_.packets_out;
    sent_at_[h.sequence] = Clock::now();
    awaiting_[h.sequence] = true;
  } else {
    ++counters_.send_errors;
  }
}

void UdpRobot::takeLinkFigures(LinkFigures& out) {
  std::lock_guard<std::mutex> lock(figures_mutex_);
  out = std::move(window_);
  window_ = LinkFigures{};
}

UdpRobotCounters UdpRobot::counters() const {
  std::lock_guard<std::mutex> lock(figures_mutex_);
  return counters_;
}

void UdpRobot::diagnostics(std::vector<std::pair<std::string, std::string>>& out) {
  const UdpRobotCounters c = counters();
  out.emplace_back("robot_address", robot_.toString());
  out.emplace_back("packets_in", std::to_string(c.packets_in));
  out.emplace_back("packets_out", std::to_string(c.packets_out));
  out.emplace_back("wrong_length", std::to_string(c.wrong_length));
  out.emplace_back("stale_or_out_of_order", std::to_string(c.stale));
  out.emplace_back("sequence_resyncs", std::to_string(c.resyncs));
  out.emplace_back("sequence_gaps", std::to_string(c.skipped));
  out.emplace_back("faulty_readings", std::to_string(c.faulty));
  out.emplace_back("announces", std::to_string(c.announces));
  out.emplace_back("send_errors", std::to_string(c.send_errors));
  out.emplace_back("estimator_rejected_inputs", std::to_string(c.estimator_rejected));
  RobotStatus st;
  {
    std::lock_guard<std::mutex> lock(figures_mutex_);
    st = status_;
  }
  out.emplace_back("motors_enabled", st.motors_enabled ? "true" : "false");
  out.emplace_back("calibrated", st.calibrated ? "true" : "false");
  out.emplace_back("battery_charge", number(st.battery_charge));
  out.emplace_back("max_drive_temperature_c", number(st.max_drive_temperature));
  out.emplace_back("estimator_healthy", st.estimator_healthy ? "true" : "false");
}

}  // namespace cassie_irl::hw
