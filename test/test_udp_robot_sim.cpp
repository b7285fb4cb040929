// UdpRobotSim over real loopback sockets, in-process: the simulated robot on an ephemeral port,
// a test client socket on another; the tests drive the robot with serveOnce() (lockstep) or
// tick() (realtime ticks without the wall clock), so they are deterministic.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/hw/udp_robot_sim.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using namespace cassie_irl::hw;

namespace {

constexpr std::size_t kLeftKneeMotor = 3, kLeftKneeJoint = 3;

UdpRobotSimConfig testConfig(RobotSimMode mode = RobotSimMode::kLockstep) {
  UdpRobotSimConfig c;
  c.port = 0;  // ephemeral: parallel tests do not collide
  c.mode = mode;
  return c;
}

// the user's side: a socket on an ephemeral port that sends torque packets to the robot
struct Client {
  UdpSocket socket{"127.0.0.1", 0};
  Endpoint robot;
  std::uint8_t seq = 0;
  std::array<std::uint8_t, 2048> rx{};

  explicit Client(const UdpRobotSim& sim) : robot(Endpoint::resolve("127.0.0.1", sim.port())) {}

  void send(const MotorArray& torque) {
    CassieUserIn in;
    in.torque = torque;
    sendAs(++seq, in);
  }
  void sendAs(std::uint8_t sequence, const CassieUserIn& in) {
    CassieUserInDatagram dg{};
    writeDatagram(PacketHeader{sequence, 0}, in, dg);
    ASSERT_EQ(socket.sendTo(dg.data(), dg.size(), robot), SendStatus::kOk);
  }
  void sendRaw(std::size_t bytes) {
    std::vector<std::uint8_t> junk(bytes, 0x5A);
    ASSERT_EQ(socket.sendTo(junk.data(), junk.size(), robot), SendStatus::kOk);
  }
  // the next state packet, if one comes within timeout_ms
  bool receive(CassieOut& out, PacketHeader& header, int timeout_ms = 200) {
    const RecvResult r = socket.receive(rx.data(), rx.size(), timeout_ms);
    return r.status == RecvStatus::kOk && readDatagram(rx.data(), r.size, header, out);
  }
  // reads every state packet that comes, each within timeout_ms of the previous
  int drain(int timeout_ms = 50) {
    int n = 0;
    while (socket.receive(rx.data(), rx.size(), timeout_ms).status == RecvStatus::kOk) ++n;
    return n;
  }
};

MotorArray kneeTorque(double tau) {
  MotorArray t{};
  t[kLeftKneeMotor] = tau;
  return t;
}

}  // namespace

TEST(UdpRobotSimTest, LockstepAnswersEachPacketWithOnePhysicsStep) {
  UdpRobotSim robot(testConfig());
  ASSERT_NE(robot.port(), 0);
  Client client(robot);
  EXPECT_EQ(robot.serveOnce(0), ServeResult::kNoPacket);  // nothing sent: no step, no reply
  EXPECT_EQ(robot.simTime(), 0.0);
  for (int i = 1; i <= 20; ++i) {
    client.send(MotorArray{});
    ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
    CassieOut out;
    PacketHeader h;
    ASSERT_TRUE(client.receive(out, h)) << "packet " << i;
    EXPECT_EQ(h.sequence, static_cast<std::uint8_t>(i));  // the robot's own count
    EXPECT_EQ(h.last_received, client.seq);               // our sequence number looped back
    EXPECT_NEAR(robot.simTime(), i * 5e-4, 1e-9);
    EXPECT_TRUE(out.is_calibrated);
    EXPECT_EQ(out.pelvis.radio.channel[8], 1.0);
  }
  EXPECT_EQ(client.drain(), 0);  // exactly one reply per packet
  const UdpRobotSimCounters c = robot.counters();
  EXPECT_EQ(c.packets_in, 20u);
  EXPECT_EQ(c.packets_out, 20u);
  EXPECT_EQ(c.ticks, 20u);
  EXPECT_EQ(robot.lastSender().port(), client.socket.localPort());
}

TEST(UdpRobotSimTest, TorqueSentArrivesAtTheMotorsAndMovesTheJoint) {
  UdpRobotSim robot(testConfig());
  ASSERT_TRUE(robot.sim().onGantry());
  Client client(robot);
  auto run = [&](double tau) {
    robot.restart();
    const double q0 = robot.sim().sensors().q[kLeftKneeJoint];
    CassieOut out;
    PacketHeader h;
    for (int i = 0; i < 200; ++i) {  // 0.1 s
      client.send(kneeTorque(tau));
      EXPECT_EQ(robot.serveOnce(200), ServeResult::kStepped);
      EXPECT_TRUE(client.receive(out, h));
      if (i == 10) {
        // past the 3 ms motor delay the drive reports the torque it delivers
        EXPECT_NEAR(out.legs[0].drives[kKneeDrive].torque, tau, 0.05 * std::abs(tau));
        EXPECT_NEAR(robot.sim().sensors().motor_torque[kLeftKneeMotor], tau, 0.05 * std::abs(tau));
      }
    }
    EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], tau);
    RobotMeasurement m;
    EXPECT_TRUE(toRobotMeasurement(out, Calibration{}, m));
    EXPECT_NEAR(m.q[kLeftKneeJoint], robot.sim().sensors().q[kLeftKneeJoint], 1e-5);
    return m.q[kLeftKneeJoint] - q0;
  };
  const double up = run(30.0), down = run(-30.0);
  EXPECT_GT(up, 0.02);  // a positive knee torque turns the knee the positive way
  EXPECT_LT(down, -0.02);
}

TEST(UdpRobotSimTest, SafeTorqueOffDeliversZeroTorque) {
  UdpRobotSimConfig config = testConfig();
  config.motors_enabled = false;  // the config key
  UdpRobotSim robot(config);
  Client client(robot);
  CassieOut out;
  PacketHeader h;
  for (int i = 0; i < 20; ++i) {
    client.send(kneeTorque(30.0));
    ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
    ASSERT_TRUE(client.receive(out, h));
  }
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 0.0);
  EXPECT_EQ(robot.sim().sensors().motor_torque[kLeftKneeMotor], 0.0);
  EXPECT_EQ(out.pelvis.radio.channel[8], -1.0);  // the SA switch reads off
  EXPECT_EQ(out.legs[0].drives[kKneeDrive].torque, 0.0);
  EXPECT_EQ(robot.counters().sto_ticks, 20u);

  robot.setMotorsEnabled(true);  // the API call
  for (int i = 0; i < 20; ++i) {
    client.send(kneeTorque(30.0));
    ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
    ASSERT_TRUE(client.receive(out, h));
  }
  EXPECT_EQ(out.pelvis.radio.channel[8], 1.0);
  EXPECT_NEAR(robot.sim().sensors().motor_torque[kLeftKneeMotor], 30.0, 1.5);
  robot.setMotorsEnabled(false);
  for (int i = 0; i < 10; ++i) {  // past the delay line, the drives deliver nothing
    client.send(kneeTorque(30.0));
    ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
  }
  EXPECT_EQ(robot.sim().sensors().motor_torque[kLeftKneeMotor], 0.0);
  EXPECT_EQ(robot.counters().sto_ticks, 30u);
}

TEST(UdpRobotSimTest, SilenceOfMoreThanTenMillisecondsZeroesTheTorqueUntilPacketsReturn) {
  UdpRobotSim robot(testConfig(RobotSimMode::kRealtime));
  Client client(robot);
  for (int i = 0; i < 10; ++i) {
    client.send(kneeTorque(20.0));
    ASSERT_TRUE(robot.waitReadable(200));
    ASSERT_EQ(robot.tick(), ServeResult::kStepped);
  }
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 20.0);
  // realtime: a state packet every tick, to the last sender, packets or not
  for (int i = 0; i < 20; ++i) robot.tick();  // 20 silent ticks = 10 ms: still held
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 20.0);
  EXPECT_EQ(robot.counters().heartbeat_trips, 0u);
  robot.tick();  // the 21st: past 10 ms
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 0.0);
  for (int i = 0; i < 9; ++i) robot.tick();
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 0.0);
  EXPECT_EQ(robot.sim().sensors().motor_torque[kLeftKneeMotor], 0.0);  // delivered, after the delay
  UdpRobotSimCounters c = robot.counters();
  EXPECT_EQ(c.heartbeat_trips, 1u);
  EXPECT_EQ(c.heartbeat_ticks, 10u);
  EXPECT_EQ(c.packets_out, 40u);
  EXPECT_EQ(client.drain(), 40);
  // packets return: torque returns
  client.send(kneeTorque(15.0));
  ASSERT_TRUE(robot.waitReadable(200));
  robot.tick();
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 15.0);
  EXPECT_EQ(robot.counters().heartbeat_trips, 1u);
}

// a power cycle in the realtime loop (cassie_udp_sim's SIGUSR2): the robot sends nothing while
// it is off, comes back at its start (the reference's standing height, time 0) for the driver's
// next packet, and counts a power cycle, not a reset
TEST(UdpRobotSimTest, APowerCycleGoesSilentThenStartsAgainForTheDriver) {
  UdpRobotSimConfig config = testConfig(RobotSimMode::kRealtime);
  config.start = RobotSimStart::kReference;
  config.wait_for_driver = true;
  UdpRobotSim robot(config);
  Client client(robot);
  std::atomic<bool> stop{false};
  std::thread loop([&] { robot.run(stop); });
  client.send(MotorArray{});  // the driver's first packet starts the robot's clock
  CassieOut out;
  PacketHeader header;
  ASSERT_TRUE(client.receive(out, header));
  // zero torque: the robot sags for 0.3 s, and its lowest height goes down with it
  for (int i = 0; i < 60; ++i) {
    client.send(MotorArray{});
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const UdpRobotSimCounters before = robot.counters();
  ASSERT_GT(robot.simTime(), 0.2);
  ASSERT_LT(before.min_pelvis_height, 1e8);
  robot.powerCycle(0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  client.drain(20);  // what was in flight when it went off
  // off: no state packet for the rest of the 0.5 s, whatever the driver sends
  const auto off_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(150);
  int while_off = 0;
  while (std::chrono::steady_clock::now() < off_until) {
    client.send(MotorArray{});
    while_off += client.drain(5);
  }
  EXPECT_EQ(while_off, 0);
  // on again: the next packet gets answers, from a robot back at its start
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  client.send(MotorArray{});
  EXPECT_TRUE(client.receive(out, header, 500));
  const UdpRobotSimCounters after = robot.counters();
  stop = true;
  loop.join();
  EXPECT_EQ(after.power_cycles, 1u);
  EXPECT_EQ(after.resets, before.resets);  // a power cycle is not an unstable episode
  EXPECT_LT(robot.simTime(), 0.2);         // time starts again
  EXPECT_GT(after.ticks, before.ticks);
  EXPECT_GT(after.min_pelvis_height, before.min_pelvis_height);  // the lowest height starts again
}

TEST(UdpRobotSimTest, NonFiniteTorqueBecomesZero) {
  UdpRobotSim robot(testConfig());
  Client client(robot);
  client.send(kneeTorque(20.0));
  ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 20.0);
  MotorArray bad = kneeTorque(20.0);
  bad[7] = std::numeric_limits<double>::quiet_NaN();
  client.send(bad);
  ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
  for (double t : robot.appliedTorque()) EXPECT_EQ(t, 0.0);  // the whole command, not one motor
  bad[7] = std::numeric_limits<double>::infinity();
  client.send(bad);
  ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
  for (double t : robot.appliedTorque()) EXPECT_EQ(t, 0.0);
  EXPECT_EQ(robot.counters().nan_commands, 2u);
  for (int i = 0; i < 10; ++i) {
    client.send(bad);
    robot.serveOnce(200);
  }
  for (double q : robot.sim().sensors().q) EXPECT_TRUE(std::isfinite(q));
}

TEST(UdpRobotSimTest, InjectedLossDropsAboutTheConfiguredFractionEachWay) {
  auto measure = [](std::uint64_t seed) {
    UdpRobotSimConfig config = testConfig();
    config.loss = 0.2;
    config.loss_seed = seed;
    UdpRobotSim robot(config);
    Client client(robot);
    const int n = 2000;
    int replies = 0;
    CassieOut out;
    PacketHeader h;
    for (int i = 0; i < n; ++i) {
      client.send(MotorArray{});
      EXPECT_TRUE(robot.waitReadable(200));
      const std::uint64_t sent_before = robot.counters().packets_out;
      robot.serveOnce(0);  // takes what is queued, or (injected loss) nothing
      if (robot.counters().packets_out > sent_before) replies += client.receive(out, h) ? 1 : 0;
    }
    replies += client.drain(20);
    const UdpRobotSimCounters c = robot.counters();
    EXPECT_EQ(c.lost_in + c.packets_in, static_cast<std::uint64_t>(n));
    EXPECT_EQ(c.packets_in, c.ticks);  // lockstep: a lost packet steps nothing
    EXPECT_EQ(c.lost_out + c.packets_out, c.ticks);
    EXPECT_EQ(static_cast<std::uint64_t>(replies), c.packets_out);
    const double in_rate = static_cast<double>(c.lost_in) / n;
    const double out_rate = static_cast<double>(c.lost_out) / c.ticks;
    // 2000 Bernoulli(0.2) draws: standard deviation 0.009; the bounds are 4.5 of it
    EXPECT_GT(in_rate, 0.16);
    EXPECT_LT(in_rate, 0.24);
    EXPECT_GT(out_rate, 0.16);
    EXPECT_LT(out_rate, 0.24);
    return c.lost_in * 100000 + c.lost_out;
  };
  const std::uint64_t a = measure(3), b = measure(3), c = measure(4);
  EXPECT_EQ(a, b);  // seeded: the same losses again
  EXPECT_NE(a, c);
}

TEST(UdpRobotSimTest, WrongLengthAndOutOfOrderDatagramsAreCountedAndIgnored) {
  UdpRobotSim robot(testConfig());
  Client client(robot);
  client.sendRaw(59);
  client.sendRaw(61);
  client.sendRaw(699);  // a state packet sent to the robot
  EXPECT_EQ(robot.serveOnce(20), ServeResult::kNoPacket);
  EXPECT_EQ(robot.counters().wrong_length, 3u);
  EXPECT_EQ(robot.counters().ticks, 0u);
  EXPECT_EQ(client.drain(), 0);  // nothing valid, nothing answered
  CassieUserIn in;
  in.torque[kLeftKneeMotor] = 11.0;
  client.sendAs(50, in);
  in.torque[kLeftKneeMotor] = 99.0;
  client.sendAs(49, in);  // older, arriving later: dropped
  client.sendRaw(3);
  usleep(20000);  // all three queued before the robot drains its socket
  ASSERT_EQ(robot.serveOnce(200), ServeResult::kStepped);
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 11.0);
  const UdpRobotSimCounters c = robot.counters();
  EXPECT_EQ(c.wrong_length, 4u);
  EXPECT_EQ(c.out_of_order, 1u);
  EXPECT_EQ(c.packets_in, 1u);
  EXPECT_EQ(c.ticks, 1u);  // one step for the burst: the newest wins
  EXPECT_EQ(client.drain(), 1);
}

TEST(UdpRobotSimTest, InjectedDelayHoldsCommandsAndStatesBackByWholeTicks) {
  UdpRobotSimConfig config = testConfig(RobotSimMode::kRealtime);
  config.delay_ticks = 4;
  UdpRobotSim robot(config);
  Client client(robot);
  client.send(kneeTorque(25.0));
  ASSERT_TRUE(robot.waitReadable(200));
  for (int i = 0; i < 4; ++i) {
    robot.tick();
    EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 0.0) << "tick " << i;
  }
  robot.tick();  // the fifth tick: four ticks after it was received
  EXPECT_EQ(robot.appliedTorque()[kLeftKneeMotor], 25.0);
  // the state packet sent at a tick is the one of four ticks before (the medulla counter the
  // simulated robot reports counts its ticks)
  for (int i = 0; i < 5; ++i) robot.tick();  // ticks 6..10
  EXPECT_EQ(client.drain(), 10);
  robot.tick();  // tick 11
  CassieOut out;
  PacketHeader h;
  ASSERT_TRUE(client.receive(out, h));
  EXPECT_EQ(out.pelvis.medulla_counter, 11 - 4);
  EXPECT_EQ(robot.sim().sensors().step, 11u);
}

TEST(UdpRobotSimTest, StartsOnTheGroundOrOnAReferenceStateAndReleasesTheGantry) {
  UdpRobotSimConfig config = testConfig(RobotSimMode::kRealtime);
  config.start = RobotSimStart::kGround;
  {
    UdpRobotSim robot(config);
    EXPECT_FALSE(robot.sim().onGantry());
  }
  config.start = RobotSimStart::kReference;
  config.reference_phase = 5;
  {
    UdpRobotSim robot(config);
    EXPECT_FALSE(robot.sim().onGantry());
    const gait::ReferenceTrajectory ref =
        gait::ReferenceTrajectory::load(sim::resolvePackagePath(config.reference_trajectory));
    const gait::ReferenceSample& s = ref.samples[5];
    for (int i = 7; i < robot.sim().model()->nq; ++i) EXPECT_NEAR(robot.sim().data()->qpos[i], s.qpos[i], 1e-9);
  }
  config.start = RobotSimStart::kGantry;
  config.gantry_release_after = 0.005;  // 10 ticks
  UdpRobotSim robot(config);
  for (int i = 0; i < 10; ++i) robot.tick();
  EXPECT_TRUE(robot.sim().onGantry());
  robot.tick();
  EXPECT_FALSE(robot.sim().onGantry());
}

TEST(UdpRobotSimTest, ConfigFileIsReadAndCheckedByKey) {
  const UdpRobotSimConfig c = loadUdpRobotSimConfig(sim::resolvePackagePath("config/udp_sim.yaml"));
  EXPECT_EQ(c.bind_address, "127.0.0.1");
  EXPECT_EQ(c.port, 25000);
  EXPECT_EQ(c.mode, RobotSimMode::kLockstep);
  EXPECT_EQ(c.heartbeat_ticks, 20);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cassie_udp_sim_cfg_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& text) {
    const std::string path = (dir / "udp.yaml").string();
    std::ofstream(path) << text;
    return path;
  };
  EXPECT_EQ(loadUdpRobotSimConfig(write("mode: realtime\nloss: 0.02\n")).mode, RobotSimMode::kRealtime);
  EXPECT_THROW(loadUdpRobotSimConfig(write("los: 0.02\n")), ConfigError);
  EXPECT_THROW(loadUdpRobotSimConfig(write("loss: 1.5\n")), ConfigError);
  EXPECT_THROW(loadUdpRobotSimConfig(write("mode: fast\n")), ConfigError);
  EXPECT_THROW(loadUdpRobotSimConfig(write("port: 70000\n")), ConfigError);
  EXPECT_THROW(loadUdpRobotSimConfig(write("start: sky\n")), ConfigError);
  std::filesystem::remove_all(dir);
}

TEST(UdpRobotSimTest, APortInUseIsRefusedWithTheFix) {
  UdpRobotSim robot(testConfig());
  UdpRobotSimConfig config = testConfig();
  config.port = robot.port();
  try {
    UdpRobotSim second(config);
    FAIL() << "a second robot bound the same port";
  } catch (const NetworkError& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
}
