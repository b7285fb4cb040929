#include "cassie_irl/hw/udp_robot_sim.h"

#include <poll.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <ostream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/gait/reference_start.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::hw {
namespace {

constexpr double kTickSeconds = 5e-4;  // the robot's 2 kHz
constexpr long kTickNanos = 500000;
constexpr int kSkipAheadTicks = 20;  // realtime: this far behind, skip ahead instead of racing

void addNanos(timespec& t, long ns) {
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1000000000L) {
    t.tv_nsec -= 1000000000L;
    ++t.tv_sec;
  }
}

long long diffNanos(const timespec& a, const timespec& b) {  // a - b
  return (static_cast<long long>(a.tv_sec) - b.tv_sec) * 1000000000LL + (a.tv_nsec - b.tv_nsec);
}

std::uint16_t checkedPort(int port) {
  if (port < 0 || port > 65535) {
    throw InvalidArgument("UdpRobotSim: port " + std::to_string(port) + " is outside [0, 65535] (0: ephemeral)");
  }
  return static_cast<std::uint16_t>(port);
}

}  // namespace

RobotSimMode parseRobotSimMode(const std::string& name) {
  if (name == "lockstep") return RobotSimMode::kLockstep;
  if (name == "realtime") return RobotSimMode::kRealtime;
  throw ConfigError("mode '" + name +
                    "' is not a mode of the simulated robot; use lockstep (one 0.5 ms step per "
                    "received packet) or realtime (2 kHz on the wall clock)");
}

RobotSimStart parseRobotSimStart(const std::string& name) {
  if (name == "gantry") return RobotSimStart::kGantry;
  if (name == "ground") return RobotSimStart::kGround;
  if (name == "reference") return RobotSimStart::kReference;
  throw ConfigError("start '" + name +
                    "' is not a start of the simulated robot; use gantry (held by the pelvis), "
                    "ground (standing on its feet) or reference (a sample of reference_trajectory)");
}

const char* toString(RobotSimMode mode) { return mode == RobotSimMode::kLockstep ? "lockstep" : "realtime"; }

const char* toString(RobotSimStart start) {
  switch (start) {
    case RobotSimStart::kGantry:
      return "gantry";
    case RobotSimStart::kGround:
      return "ground";
    default:
      return "reference";
  }
}

UdpRobotSimConfig loadUdpRobotSimConfig(const std::string& path, std::ostream* log) {
  UdpRobotSimConfig c;
  const YAML::Node n = loadYamlFile(path, "simulated robot (cassie_udp_sim) config");
  checkKeys(n,
            {"bind_address", "port", "mode", "sim_config", "start", "reference_trajectory", "reference_phase",
             "gantry_release_after", "wait_for_driver", "motors_enabled", "heartbeat_ticks", "loss", "loss_seed",
             "delay_ticks", "calibration", "print_period"},
            path);
  std::string mode = toString(c.mode), start = toString(c.start);
  readKey(n, "bind_address", c.bind_address, path, log);
  readKey(n, "port", c.port, path, log);
  readKey(n, "mode", mode, path, log);
  readKey(n, "sim_config", c.sim_config, path, log);
  readKey(n, "start", start, path, log);
  readKey(n, "reference_trajectory", c.reference_trajectory, path, log);
  readKey(n, "reference_phase", c.reference_phase, path, log);
  readKey(n, "gantry_release_after", c.gantry_release_after, path, log);
  readKey(n, "motors_enabled", c.motors_enabled, path, log);
  readKey(n, "heartbeat_ticks", c.heartbeat_ticks, path, log);
  readKey(n, "wait_for_driver", c.wait_for_driver, path, log);
  readKey(n, "loss", c.loss, path, log);
  readKey(n, "loss_seed", c.loss_seed, path, log);
  readKey(n, "delay_ticks", c.delay_ticks, path, log);
  readKey(n, "calibration", c.calibration, path, log);
  readKey(n, "print_period", c.print_period, path, log);
  try {
    c.mode = parseRobotSimMode(mode);
    c.start = parseRobotSimStart(start);
  } catch (const ConfigError& e) {
    throw ConfigError("config '" + path + "': " + e.what());
  }
  requireRange(c.port, 0, 65535, path, "port", "(0: an ephemeral port)");
  requireRange(c.reference_phase, 0, 1e6, path, "reference_phase", "samples");
  requireRange(c.gantry_release_after, 0, 1e6, path, "gantry_release_after", "s (0: stay held)");
  requireRange(c.heartbeat_ticks, 1, 2000, path, "heartbeat_ticks", "ticks of 0.5 ms");
  requireRange(c.loss, 0, 1, path, "loss", "(probability)");
  requireRange(c.delay_ticks, 0, 2000, path, "delay_ticks", "ticks of 0.5 ms");
  requireRange(c.print_period, 0, 3600, path, "print_period", "s");
  if (c.bind_address.empty()) {
    throw ConfigError("config '" + path + "': bind_address is empty; use 127.0.0.1 (loopback) or 0.0.0.0");
  }
  return c;
}

UdpRobotSim::UdpRobotSim(const UdpRobotSimConfig& config, std::ostream* log)
    : config_(config),
      socket_(config.bind_address, checkedPort(config.port)),
      loss_rng_(config.loss_seed),
      motors_enabled_(config.motors_enabled) {
  if (!(config_.loss >= 0.0 && config_.loss <= 1.0) || config_.delay_ticks < 0 || config_.heartbeat_ticks < 1) {
    throw InvalidArgument("UdpRobotSim: loss must be in [0, 1], delay_ticks >= 0 and heartbeat_ticks >= 1");
  }
  const std::string sim_path = sim::resolvePackagePath(config_.sim_config);
  if (log) *log << "sim config " << sim_path << ":\n";
  sim::SimConfig sim_config = sim::loadSimConfig(sim_path, log);
  if (!config_.model.empty()) {
    if (config_.model_map.empty()) {
      throw ConfigError(
          "UdpRobotSim: model '" + config_.model +
          "' needs model_map, the name map of that Cassie MJCF (e.g. config/models/menagerie_cassie_map.yaml)");
    }
    sim_config.model_path = sim::resolvePath(config_.model);
    sim_config.model_map = sim::resolvePath(config_.model_map);
    if (log) *log << "model " << sim_config.model_path << " through " << sim_config.model_map << "\n";
  }
  sim_ = std::make_unique<sim::CassieSim>(sim_config);
  physics_per_tick_ = std::max(1, static_cast<int>(std::lround(kTickSeconds / sim_->physicsTimestep())));
  if (config_.start == RobotSimStart::kReference) {
    reference_ = std::make_unique<gait::ReferenceTrajectory>(
        gait::ReferenceTrajectory::load(sim::resolvePackagePath(config_.reference_trajectory)));
    // in the simulated model's qpos layout: remapped by joint name (a model the project did not
    // write, sim config model_map), or refused naming the joint
    reference_->matchModel(sim_->model(), sim_->modelFile());
    if (config_.reference_phase >= reference_->size()) {
      throw ConfigError("reference_phase " + std::to_string(config_.reference_phase) + " is past the " +
                        std::to_string(reference_->size()) + " samples of reference_trajectory '" +
                        config_.reference_trajectory + "': pick a phase in [0, " + std::to_string(reference_->size()) +
                        ")");
    }
  }
  if (!config_.calibration.empty()) {
    calibration_ = loadCalibration(sim::resolvePackagePath(config_.calibration), log);
  }
  placeAtStart();  // the first start is not a restart
  publishCounters();
}

UdpRobotSim::~UdpRobotSim() = default;

void UdpRobotSim::restart() {
  placeAtStart();
  ++counters_.resets;
}

void UdpRobotSim::placeAtStart() {
  sim::ResetOptions options;
  options.on_gantry = config_.start == RobotSimStart::kGantry;
  sim_->reset(options);
  if (reference_) {
    const gait::ReferenceSample& s = reference_->samples[config_.reference_phase];
    // the motors idle: the robot does what the user's torques say from the first packet
    gait::placeOnReference(*sim_, s, sim::MotorCommand{});
  }
  sim_->setTargetSafe(sim::MotorCommand{});
  applied_torque_.fill(0.0);
  have_command_ = false;
  ticks_since_packet_ = 0;
  heartbeat_tripped_ = false;
  filter_.reset();
  episode_ticks_ = 0;
  released_ = false;
  in_line_.assign(static_cast<std::size_t>(config_.delay_ticks), Arrival{});
  SimulatedRobotStatus status;
  status.motors_enabled = motors_enabled_.load();
  fillCassieOut(sim_->sensors(), status, calibration_, out_);
  writeDatagram(PacketHeader{}, out_, datagram_);
  out_line_.assign(static_cast<std::size_t>(config_.delay_ticks), datagram_);
}

double UdpRobotSim::simTime() const { return sim_->sensors().time; }

bool UdpRobotSim::lose() noexcept {
  if (config_.loss <= 0.0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(loss_rng_) < config_.loss;
}

bool UdpRobotSim::receiveAll(int timeout_ms) noexcept {
  bool got = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(std::max(timeout_ms, 0));
  int wait = timeout_ms;
  for (;;) {
    Endpoint from;
    const RecvResult r = socket_.receive(rx_.data(), rx_.size(), wait, &from);
    if (r.status != RecvStatus::kOk) {
      // nothing (more) queued: done once something was taken or the wait is over
      if (got || timeout_ms <= 0 || r.status == RecvStatus::kError) break;
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      wait = static_cast<int>(left.count());
      continue;
    }
    wait = 0;  // after the first datagram: only what is already queued
    if (lose()) {
      ++counters_.lost_in;
      continue;
    }
    const std::size_t size = std::min(r.size, rx_.size() + 1);  // a datagram past the buffer stays "wrong"
    if (filter_.offer(rx_.data(), size) != PacketFilter::Verdict::kAccepted) continue;
    PacketHeader header;
    if (!readDatagram(rx_.data(), size, header, latest_)) continue;
    latest_header_ = header;
    have_command_ = true;
    peer_ = from;
    ++counters_.packets_in;
    got = true;
  }
  counters_.wrong_length = filter_.counters().wrong_length;
  counters_.out_of_order = filter_.counters().stale;
  counters_.resyncs = filter_.counters().resyncs;
  return got;
}

void UdpRobotSim::sendState() noexcept {
  out_line_.push_back(datagram_);
  const CassieOutDatagram& due = out_line_.front();
  CassieOutDatagram send = due;
  out_line_.pop_front();
  if (!peer_.valid) return;  // nobody to answer yet
  send[0] = ++out_sequence_;
  send[1] = latest_header_.sequence;
  if (lose()) {
    ++counters_.lost_out;
    return;
  }
  const SendStatus s = socket_.sendTo(send.data(), send.size(), peer_);
  if (s == SendStatus::kOk) {
    ++counters_.packets_out;
  } else {
    ++counters_.send_errors;
  }
}

ServeResult UdpRobotSim::stepOnce(bool have_packet) noexcept {
  // what reaches the robot this tick, delay_ticks after it was received
  in_line_.push_back(Arrival{have_packet, have_command_ ? std::optional<CassieUserIn>(latest_) : std::nullopt});
  const Arrival arrival = in_line_.front();
  in_line_.pop_front();

  // heartbeat: once packets flowed, a silence past heartbeat_ticks zeroes the torque
  if (arrival.fresh) {
    ticks_since_packet_ = 0;
    heartbeat_tripped_ = false;
  } else if (arrival.command && ++ticks_since_packet_ > config_.heartbeat_ticks && !heartbeat_tripped_) {
    heartbeat_tripped_ = true;
    ++counters_.heartbeat_trips;
    filter_.reset();  // a controller that restarts is taken at its first packet
  }

  MotorArray torque{};
  if (arrival.command) {
    torque = torquesFromUserIn(*arrival.command, calibration_);
    const bool all_finite = std::all_of(torque.begin(), torque.end(), [](double t) { return std::isfinite(t); });
    if (!all_finite) {
      torque.fill(0.0);
      if (arrival.fresh) ++counters_.nan_commands;
    }
  }
  const bool enabled = motors_enabled_.load();
  if (!enabled) {
    torque.fill(0.0);
    ++counters_.sto_ticks;
  }
  if (heartbeat_tripped_) {
    torque.fill(0.0);
    ++counters_.heartbeat_ticks;
  }
  applied_torque_ = torque;
  sim::MotorCommand command;  // torque only: kp = kd = 0
  command.tau_ff = torque;
  sim_->setTargetSafe(command);

  if (config_.start == RobotSimStart::kGantry && config_.gantry_release_after > 0.0 && !released_ &&
      episode_ticks_ * kTickSeconds >= config_.gantry_release_after) {
    sim_->releaseGantry();
    released_ = true;
  }
  ServeResult result = ServeResult::kStepped;
  if (sim_->stepPhysics(physics_per_tick_) != sim::StepStatus::kOk) {
    restart();
    result = ServeResult::kUnstable;
  }
  ++counters_.ticks;
  ++episode_ticks_;

  SimulatedRobotStatus status;
  status.motors_enabled = enabled;
  fillCassieOut(sim_->sensors(), status, calibration_, out_);
  writeDatagram(PacketHeader{}, out_, datagram_);
  sendState();
  publishCounters();
  return result;
}

ServeResult UdpRobotSim::serveOnce(int timeout_ms) noexcept {
  if (!receiveAll(timeout_ms)) {
    publishCounters();
    return ServeResult::kNoPacket;
  }
  return stepOnce(true);
}

bool UdpRobotSim::waitReadable(int timeout_ms) const noexcept {
  pollfd p{socket_.fd(), POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
}

ServeResult UdpRobotSim::tick() noexcept {
  const bool got = receiveAll(0);
  return stepOnce(got);
}

bool UdpRobotSim::awaitDriver(const std::atomic<bool>& stop) noexcept {
  while (!stop.load()) {
    if (receiveAll(50)) return true;
  }
  return false;
}

void UdpRobotSim::run(const std::atomic<bool>& stop) {
  if (config_.mode == RobotSimMode::kLockstep) {
    while (!stop.load()) serveOnce(50);
    return;
  }
  if (config_.wait_for_driver) {
    // the robot's clock starts with the driver's first packet: a robot started on a walking
    // state of the reference does not fall before anyone commands it
    if (!awaitDriver(stop)) return;
    stepOnce(true);
  }
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  while (!stop.load()) {
    const double off_s = power_cycle_s_.exchange(0.0);
    if (off_s > 0.0) {
      // switched off: nothing is sent and what arrives is dropped, then the robot starts again
      const auto on_at = std::chrono::steady_clock::now() + std::chrono::duration<double>(off_s);
      while (!stop.load() && std::chrono::steady_clock::now() < on_at) receiveAll(10);
      placeAtStart();  // a power cycle, not an unstable episode's reset
      ++counters_.power_cycles;
      const UdpRobotSimCounters never;  // the walk's fall figures start again as at construction
      counters_.min_pelvis_height = never.min_pelvis_height;
      counters_.fell_at = never.fell_at;
      publishCounters();
      if (config_.wait_for_driver) awaitDriver(stop);
      clock_gettime(CLOCK_MONOTONIC, &next);
      continue;
    }
    tick();
    addNanos(next, kTickNanos);
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    const long long behind = diffNanos(now, next);
    counters_.worst_late = std::max(counters_.worst_late, static_cast<double>(behind) * 1e-9);
    if (behind > kSkipAheadTicks * kTickNanos) {
      counters_.late_ticks += static_cast<std::uint64_t>(behind / kTickNanos);
      ++counters_.stalls;
      next = now;
    } else if (behind > kTickNanos) {
      ++counters_.late_ticks;
    }
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR && !stop.load()) {
    }
  }
}

void UdpRobotSim::publishCounters() noexcept {
  const sim::SensorSnapshot& s = sim_->sensors();
  counters_.pelvis_x = s.pelvis_position[0];
  counters_.pelvis_y = s.pelvis_position[1];
  counters_.pelvis_z = s.pelvis_position[2];
  if (!s.on_gantry) {
    const double h = s.pelvis_position[2] - sim_->heightfield().heightAt(s.pelvis_position[0], s.pelvis_position[1]);
    counters_.min_pelvis_height = std::min(counters_.min_pelvis_height, h);
    if (h < 0.4 && counters_.fell_at < 0.0) counters_.fell_at = static_cast<double>(episode_ticks_) * kTickSeconds;
  }
  std::lock_guard<std::mutex> lock(counters_mutex_);
  published_ = counters_;
}

UdpRobotSimCounters UdpRobotSim::counters() const {
  std::lock_guard<std::mutex> lock(counters_mutex_);
  return published_;
}

}  // namespace cassie_irl::hw
