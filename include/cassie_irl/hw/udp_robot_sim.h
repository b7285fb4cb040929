// UdpRobotSim: the project's CassieSim acting as the robot behind Cassie's UDP packets, so that a
// driver faces over loopback what it would face on the robot's network.
//
// It binds (default 127.0.0.1:25000; the robot's Target PC listens on 10.10.10.3:25000) and
// answers the last sender, as cassie-mujoco-sim does. A received cassie_user_in_t's torques
// become a torque-only sim::MotorCommand (kp = kd = 0, feed-forward torque), which the CassieSim
// motor model then delays (3 ms) and limits (speed-dependent torque limit) as the drives would.
//
//   lockstep  one 0.5 ms physics step per received packet, then the reply (serveOnce)
//   realtime  2 kHz ticks on CLOCK_MONOTONIC, a state packet every tick to the last sender (tick)
//
// Robot-side safety, as published: the SA switch (radio channel 8) must be 1 or the torque is
// zero (STO: setMotorsEnabled, config motors_enabled); no valid packet for heartbeat_ticks
// ticks (20 = 10 ms) -> zero torque until packets return (realtime; in lockstep time advances
// only with packets); a non-finite torque -> the whole command zero. Fault injection: seeded
// packet loss in both directions and a delay of whole ticks in both directions.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>

#include "cassie_irl/hw/cassie_out_mapping.h"
#include "cassie_irl/hw/cassie_packets.h"
#include "cassie_irl/hw/udp_socket.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::gait {
struct ReferenceTrajectory;
}

namespace cassie_irl::hw {

enum class RobotSimMode { kLockstep, kRealtime };
enum class RobotSimStart { kGantry, kGround, kReference };

struct UdpRobotSimConfig {
  std::string bind_address = "127.0.0.1";
  int port = 25000;  // 0: an ephemeral port (tests)
  RobotSimMode mode = RobotSimMode::kLockstep;
  std::string sim_config = "config/sim.yaml";  // any model the sim config names
  // non-empty: the robot simulated instead of the sim config's model: a Cassie MJCF (not a scene)
  // adapted through model_map (model/model_adapter.h), e.g. MuJoCo Menagerie's (sim-to-sim)
  std::string model;
  std::string model_map;
  RobotSimStart start = RobotSimStart::kGantry;
  std::string reference_trajectory = "config/gait/walk.traj";  // start: reference
  int reference_phase = 0;
  double gantry_release_after = 0.0;  // s of simulated time after the start; 0 keeps it held
  bool motors_enabled = true;         // SA switch at start; false engages STO
  int heartbeat_ticks = 20;           // 10 ms at 2 kHz
  bool wait_for_driver = false;       // realtime: time starts with the first valid packet (frozen before)
  double loss = 0.0;                  // probability a datagram is lost, each direction
  std::uint64_t loss_seed = 1;
  int delay_ticks = 0;        // extra delay of whole ticks, each direction
  std::string calibration;    // encoder zeros the simulated robot reports with ("": identity)
  double print_period = 1.0;  // s between counter lines of the program (0: never)
};

// reads config/udp_sim.yaml; every key optional. Throws ConfigError naming the file and key on
// an unknown key, a wrong type or an out-of-range value.
UdpRobotSimConfig loadUdpRobotSimConfig(const std::string& path, std::ostream* log = nullptr);
RobotSimMode parseRobotSimMode(const std::string& name);    // throws ConfigError
RobotSimStart parseRobotSimStart(const std::string& name);  // throws ConfigError
const char* toString(RobotSimMode mode);
const char* toString(RobotSimStart start);

struct UdpRobotSimCounters {
  std::uint64_t ticks = 0;            // physics ticks (0.5 ms) simulated
  std::uint64_t packets_in = 0;       // valid user packets taken
  std::uint64_t packets_out = 0;      // state packets sent
  std::uint64_t wrong_length = 0;     // datagrams dropped for their length
  std::uint64_t out_of_order = 0;     // stale or repeated sequence numbers dropped
  std::uint64_t resyncs = 0;          // sender restarts followed
  std::uint64_t lost_in = 0;          // injected losses, user -> robot
  std::uint64_t lost_out = 0;         // injected losses, robot -> user
  std::uint64_t heartbeat_trips = 0;  // times the 10 ms heartbeat zeroed the torque
  std::uint64_t heartbeat_ticks = 0;  // ticks with the torque zeroed by the heartbeat
  std::uint64_t sto_ticks = 0;        // ticks with the torque zeroed by STO
  std::uint64_t nan_commands = 0;     // packets whose non-finite torque was replaced by zero
  std::uint64_t send_errors = 0;
  std::uint64_t late_ticks = 0;  // realtime ticks started more than one period late
  // realtime: times the loop fell more than 10 ms (the heartbeat) behind its clock and skipped
  // ahead - this computer stalled (not the network, not the driver) - and the worst lateness (s)
  std::uint64_t stalls = 0;
  double worst_late = 0.0;
  std::uint64_t resets = 0;        // episode restarts (start, unstable physics)
  std::uint64_t power_cycles = 0;  // powerCycle()s done: the robot switched off and on again
  // the simulator's ground truth (never sent to the driver): the pelvis position (m) and its
  // lowest height above the terrain since the start or the last power cycle (m; below 0.4: a fall)
  double pelvis_x = 0.0, pelvis_y = 0.0, pelvis_z = 0.0;
  double min_pelvis_height = 1e9;
  double fell_at = -1.0;  // s of simulated time when the pelvis first went below 0.4 m (< 0: never)
};

// what happened in one serveOnce / tick
enum class ServeResult { kStepped, kNoPacket, kUnstable };

class UdpRobotSim {
 public:
  // loads the sim config (sim::loadSimConfig of config.sim_config, package-relative paths
  // resolved), the reference trajectory when start is reference, the calibration; binds the
  // socket. Throws ConfigError / ModelError / NetworkError with the fix.
  explicit UdpRobotSim(const UdpRobotSimConfig& config, std::ostream* log = nullptr);
  ~UdpRobotSim();

  // back to the configured start (gantry / ground / reference), motors idle, counters kept (one
  // more reset counted)
  void restart();

  // lockstep: waits up to timeout_ms for a valid user packet; with one, applies its torque,
  // steps 0.5 ms and answers the sender. Never throws.
  ServeResult serveOnce(int timeout_ms) noexcept;
  // realtime: one 2 kHz tick without waiting: takes the newest valid packet, steps 0.5 ms, sends
  // the state to the last sender. Never throws.
  ServeResult tick() noexcept;
  // waits up to timeout_ms until a datagram is queued for the robot, without taking it (lets a
  // test or tool pace tick() on arrivals)
  bool waitReadable(int timeout_ms) const noexcept;
  // the mode's loop until stop is set (realtime: absolute CLOCK_MONOTONIC deadlines every
  // 0.5 ms; after falling more than 20 ticks behind it skips ahead instead of racing)
  void run(const std::atomic<bool>& stop);

  // realtime: switch the robot off for silence_s (no state packets, commands ignored), then on
  // again at its start (gantry / ground / reference) as after a reboot, waiting for the driver
  // when wait_for_driver is set: a driver with a restart_silence below silence_s starts a new
  // episode and a fresh estimate. The lowest height and the fall time start again; the other
  // counters are kept. Thread-safe, done at the next tick
  void powerCycle(double silence_s) { power_cycle_s_.store(silence_s); }

  // the SA switch; thread-safe, takes effect at the next tick
  void setMotorsEnabled(bool enabled) { motors_enabled_.store(enabled); }
  bool motorsEnabled() const { return motors_enabled_.load(); }

  UdpRobotSimCounters counters() const;  // thread-safe copy
  std::uint16_t port() const { return socket_.localPort(); }
  // the sender of the last valid user packet: where the state packets go
  const Endpoint& lastSender() const { return peer_; }
  const UdpRobotSimConfig& config() const { return config_; }
  // the simulation (tests; not thread-safe against a running loop)
  const sim::CassieSim& sim() const { return *sim_; }
  sim::CassieSim& sim() { return *sim_; }
  // the torque command in force for the last step (joint side, after safety)
  const MotorArray& appliedTorque() const { return applied_torque_; }
  double simTime() const;

 private:
  // the robot placed at the configured start, motors idle, nothing counted (the first start, a
  // restart, a power cycle)
  void placeAtStart();
  // wait_for_driver: takes packets until the driver's first valid one (true) or stop (false)
  bool awaitDriver(const std::atomic<bool>& stop) noexcept;
  // reads datagrams (the first waiting up to timeout_ms, then what is queued); true when a valid
  // packet was taken into latest_
  bool receiveAll(int timeout_ms) noexcept;
  void publishCounters() noexcept;
  ServeResult stepOnce(bool have_packet) noexcept;
  void sendState() noexcept;
  bool lose() noexcept;

  UdpRobotSimConfig config_;
  std::unique_ptr<sim::CassieSim> sim_;
  std::unique_ptr<gait::ReferenceTrajectory> reference_;
  Calibration calibration_;
  UdpSocket socket_;
  PacketFilter filter_{kCassieUserInBytes};
  std::mt19937_64 loss_rng_;
  std::atomic<bool> motors_enabled_{true};
  std::atomic<double> power_cycle_s_{0.0};  // > 0: a power cycle of this many seconds is asked for
  UdpRobotSimCounters counters_;            // the loop's own
  UdpRobotSimCounters published_;           // a copy for other threads, under counters_mutex_
  mutable std::mutex counters_mutex_;
  Endpoint peer_;

  // the newest valid user packet and its header
  CassieUserIn latest_{};
  PacketHeader latest_header_{};
  bool have_command_ = false;
  int ticks_since_packet_ = 0;
  bool heartbeat_tripped_ = false;
  // delay lines of whole ticks: what arrived in (fresh: a packet this tick; the command held,
  // empty before the first), the state datagrams out
  struct Arrival {
    bool fresh = false;
    std::optional<CassieUserIn> command;
  };
  std::deque<Arrival> in_line_;
  std::deque<CassieOutDatagram> out_line_;
  std::uint8_t out_sequence_ = 0;
  std::uint64_t episode_ticks_ = 0;
  int physics_per_tick_ = 1;
  bool released_ = false;
  MotorArray applied_torque_{};
  CassieOut out_{};
  CassieOutDatagram datagram_{};
  std::array<std::uint8_t, 2048> rx_{};
};

}  // namespace cassie_irl::hw
