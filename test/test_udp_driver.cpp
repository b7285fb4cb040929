// hw::UdpRobot (the core of cassie_udp_driver) over real loopback sockets: against the simulated
// robot (hw::UdpRobotSim, the project's CassieSim behind the packets) and against a hand-made
// robot socket that sends what a faulty robot might.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/hw/pd_law.h"
#include "cassie_irl/hw/udp_robot.h"
#include "cassie_irl/hw/udp_robot_sim.h"

using namespace cassie_irl;
using namespace cassie_irl::hw;

namespace {

UdpRobotConfig driverConfig(int robot_port) {
  UdpRobotConfig c;
  c.bind_port = 0;
  c.robot_port = robot_port;
  return c;
}

// the simulated robot in lockstep on its own thread: one physics step per driver packet
struct SimThread {
  explicit SimThread(UdpRobotSimConfig c) {
    c.port = 0;
    sim = std::make_unique<UdpRobotSim>(c);
    thread = std::thread([this] { sim->run(stop); });
  }
  ~SimThread() {
    stop = true;
    thread.join();
  }
  std::unique_ptr<UdpRobotSim> sim;
  std::atomic<bool> stop{false};
  std::thread thread;
};

// a robot that is a bare socket: the test decides every byte it sends
struct FakeRobot {
  FakeRobot() : socket("127.0.0.1", 0) {
    sim::SimConfig sc = sim::loadSimConfig(sim::resolvePath("config/sim.yaml"));
    sim = std::make_unique<sim::CassieSim>(sc);
    fillCassieOut(sim->sensors(), SimulatedRobotStatus{}, Calibration{}, out);
  }
  void send(const Endpoint& to) {
    PacketHeader h;
    h.sequence = ++sequence;
    CassieOutDatagram d;
    writeDatagram(h, out, d);
    socket.sendTo(d.data(), d.size(), to);
  }
  // the driver's next torque packet (false: none within 200 ms)
  bool receive(CassieUserIn& in) {
    std::array<std::uint8_t, 256> buf{};
    const RecvResult r = socket.receive(buf.data(), buf.size(), 200);
    PacketHeader h;
    return r.status == RecvStatus::kOk && readDatagram(buf.data(), r.size, h, in);
  }
  UdpSocket socket;
  std::unique_ptr<sim::CassieSim> sim;
  CassieOut out{};
  std::uint8_t sequence = 0;
};

Endpoint driverEndpoint(const UdpRobot& d) { return Endpoint::resolve("127.0.0.1", d.localPort()); }

}  // namespace

TEST(PdLaw, IsThePdLawOfTheDrivesClampedAndSafeOnNonFiniteInput) {
  const sim::MotorArray limit = motorTorqueLimits();
  sim::MotorCommand c = sim::MotorCommand::withDefaultGains(sim::MotorArray{});
  c.q[2] = 0.1;
  c.tau_ff[3] = 2.0;
  sim::MotorArray q{}, qd{};
  qd[0] = 1.0;
  const sim::MotorArray tau = pdTorque(c, q, qd, limit);
  EXPECT_NEAR(tau[2], 88.0 * 0.1, 1e-12);
  EXPECT_NEAR(tau[0], -10.0 * 1.0, 1e-12);
  EXPECT_NEAR(tau[3], 2.0, 1e-12);
  // a target far away saturates at the motor's output torque limit
  c.q[4] = 100.0;
  EXPECT_NEAR(pdTorque(c, q, qd, limit)[4], limit[4], 1e-12);
  EXPECT_NEAR(limit[4], 45.0, 1e-9);
  // a non-finite position measurement: damping on that motor; a non-finite velocity: zero
  q[0] = std::nan("");
  EXPECT_NEAR(pdTorque(c, q, qd, limit)[0], -10.0, 1e-12);
  qd[0] = INFINITY;
  EXPECT_EQ(pdTorque(c, q, qd, limit)[0], 0.0);
  // a non-finite command: damping with the published gain
  sim::MotorCommand bad = c;
  bad.kp[1] = std::nan("");
  sim::MotorArray q2{}, qd2{};
  qd2[1] = 2.0;
  EXPECT_NEAR(pdTorque(bad, q2, qd2, limit)[1], -20.0, 1e-12);
}

TEST(UdpDriver, AnnouncesItselfFindsTheSimulatedRobotAndReadsItsState) {
  UdpRobotSimConfig sc;
  sc.mode = RobotSimMode::kLockstep;
  SimThread robot(sc);
  UdpRobot driver(driverConfig(robot.sim->port()));
  // the simulator answers the last sender: the first read is silent, its announce finds it
  ReadStatus s = driver.read(0.05);
  int ticks = 0;
  while (s != ReadStatus::kOk && ticks++ < 20) s = driver.read(0.05);
  ASSERT_EQ(s, ReadStatus::kOk);
  EXPECT_GE(driver.counters().announces, 1u);
  // the state the driver builds is the simulator's, through the packets
  for (int k = 0; k < 50; ++k) {
    driver.write();
    ASSERT_EQ(driver.read(0.1), ReadStatus::kOk);
  }
  const sim::SensorSnapshot& truth = robot.sim->sim().sensors();
  for (std::size_t j = 0; j < model::kNumJoints; ++j) EXPECT_NEAR(driver.sensors().q[j], truth.q[j], 1e-3) << j;
  EXPECT_TRUE(driver.motorsEnabled());
  EXPECT_GE(driver.counters().packets_in, 50u);
}

TEST(UdpDriver, ItsPdLawOverUdpMovesTheRobotAsTheSimulatedDrivesOwnPdDoes) {
  // the same command through the driver (PD law on the user's side, torques over UDP, one tick
  // late) and in-process (CassieSim's drives run the PD law themselves)
  UdpRobotSimConfig sc;
  sc.mode = RobotSimMode::kLockstep;
  sc.start = RobotSimStart::kGantry;
  SimThread robot(sc);
  UdpRobot driver(driverConfig(robot.sim->port()));
  while (driver.read(0.05) != ReadStatus::kOk) {
  }
  sim::CassieSim local(robot.sim->sim().config());
  sim::MotorArray target{};
  for (std::size_t m = 0; m < model::kNumMotors; ++m) target[m] = driver.sensors().q[model::kMotorToJoint[m]];
  target[2] += 0.3;  // both hip pitches forwards, the knees bent further
  target[7] += 0.3;
  target[3] -= 0.2;
  target[8] -= 0.2;
  const sim::MotorCommand c = sim::MotorCommand::withDefaultGains(target);
  driver.command(c);
  local.setTarget(c);
  const double start = driver.sensors().q[model::kMotorToJoint[2]];
  for (int k = 0; k < 1000; ++k) {  // 0.5 s
    driver.write();
    ASSERT_NE(driver.read(0.1), ReadStatus::kSilent);
    local.stepPhysics(1);
  }
  EXPECT_GT(driver.sensors().q[model::kMotorToJoint[2]] - start, 0.1);  // it moved
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    EXPECT_NEAR(driver.sensors().q[model::kMotorToJoint[m]], local.sensors().q[model::kMotorToJoint[m]], 0.02)
        << model::kMotorNames[m];
  }
  EXPECT_GE(robot.sim->counters().packets_in, 1000u);
}

TEST(UdpDriver, SendsZeroTorqueWhileTheRobotsMotorsAreDisabled) {
  UdpRobotSimConfig sc;
  sc.mode = RobotSimMode::kLockstep;
  SimThread robot(sc);
  UdpRobot driver(driverConfig(robot.sim->port()));
  while (driver.read(0.05) != ReadStatus::kOk) {
  }
  sim::MotorCommand c = sim::MotorCommand::withDefaultGains(sim::MotorArray{});
  for (double& t : c.tau_ff) t = 5.0;
  driver.command(c);
  driver.write();
  ASSERT_EQ(driver.read(0.1), ReadStatus::kOk);
  double sum = 0.0;
  for (double t : driver.lastTorque()) sum += std::abs(t);
  EXPECT_GT(sum, 10.0);
  robot.sim->setMotorsEnabled(false);  // the SA switch off: STO
  for (int k = 0; k < 5; ++k) {
    driver.write();
    ASSERT_EQ(driver.read(0.1), ReadStatus::kOk);
  }
  EXPECT_FALSE(driver.motorsEnabled());
  driver.write();
  for (double t : driver.lastTorque()) EXPECT_EQ(t, 0.0);
  EXPECT_GT(driver.counters().disabled_ticks, 0u);
}

TEST(UdpDriver, ANonFiniteOrOutOfRangeReadingIsAFaultAnsweredWithDamping) {
  FakeRobot robot;
  UdpRobot driver(driverConfig(robot.socket.localPort()));
  const Endpoint to = driverEndpoint(driver);
  robot.send(to);
  ASSERT_EQ(driver.read(0.2), ReadStatus::kOk);
  sim::MotorCommand c = sim::MotorCommand::withDefaultGains(sim::MotorArray{});
  for (double& t : c.tau_ff) t = 5.0;
  driver.command(c);
  const CassieOut good = robot.out;
  // a NaN joint velocity and position
  robot.out.legs[0].drives[kKneeDrive].position = std::nanf("");
  robot.out.legs[1].drives[kHipRollDrive].velocity = 3.0;
  robot.send(to);
  EXPECT_EQ(driver.read(0.2), ReadStatus::kFault);
  driver.write();
  CassieUserIn in;
  // the first datagram the fake robot reads may be the announce of nothing: take the newest
  ASSERT_TRUE(robot.receive(in));
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    EXPECT_TRUE(std::isfinite(driver.lastTorque()[m]));
    EXPECT_LE(std::abs(driver.lastTorque()[m]), motorTorqueLimits()[m]);
  }
  // damping only: -kd qd, no feed-forward
  EXPECT_NEAR(driver.lastTorque()[5], -10.0 * 3.0, 1e-4);
  EXPECT_NEAR(driver.lastTorque()[3], 0.0, 1e-9);
  // a joint far outside its range is a fault too
  robot.out = good;
  robot.out.legs[0].drives[kHipYawDrive].position = 25.0f;
  robot.send(to);
  EXPECT_EQ(driver.read(0.2), ReadStatus::kFault);
  EXPECT_EQ(driver.counters().faulty, 2u);
  // a good reading again: the held command applies
  robot.out = good;
  robot.send(to);
  EXPECT_EQ(driver.read(0.2), ReadStatus::kOk);
  driver.write();
  EXPECT_GT(driver.lastTorque()[3], 0.0);
}

TEST(UdpDriver, ANonFiniteCommandIsHeldAsTheDampingCommand) {
  FakeRobot robot;
  UdpRobot driver(driverConfig(robot.socket.localPort()));
  robot.out.legs[0].drives[kKneeDrive].velocity = 2.0f;
  robot.send(driverEndpoint(driver));
  ASSERT_EQ(driver.read(0.2), ReadStatus::kOk);
  sim::MotorCommand c = sim::MotorCommand::withDefaultGains(sim::MotorArray{});
  for (double& t : c.tau_ff) t = 5.0;
  c.q[7] = std::nan("");  // one non-finite value anywhere: the whole command is refused
  driver.command(c);
  driver.write();
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    const double qd = driver.sensors().qd[model::kMotorToJoint[m]];
    EXPECT_NEAR(driver.lastTorque()[m], -model::motorSpec(m).kd * qd, 1e-4) << model::kMotorNames[m];
  }
  EXPECT_NEAR(driver.lastTorque()[3], -9.6 * 2.0, 1e-4);  // the knee's damping, no feed-forward
}

TEST(UdpDriver, ClampsTorqueToTheMotorsLimits) {
  FakeRobot robot;
  UdpRobot driver(driverConfig(robot.socket.localPort()));
  robot.send(driverEndpoint(driver));
  ASSERT_EQ(driver.read(0.2), ReadStatus::kOk);
  sim::MotorCommand c = sim::MotorCommand::withDefaultGains(sim::MotorArray{});
  for (double& k : c.kp) k = 1000.0;
  for (double& q : c.q) q = 3.0;
  driver.command(c);
  driver.write();
  CassieUserIn in;
  ASSERT_TRUE(robot.receive(in));
  const sim::MotorArray limit = motorTorqueLimits();
  for (std::size_t m = 0; m < model::kNumMotors; ++m) EXPECT_LE(std::abs(driver.lastTorque()[m]), limit[m] + 1e-9);
  // and the packet carries exactly that (float32 on the wire)
  bool any_at_limit = false;
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    EXPECT_NEAR(in.torque[m], driver.lastTorque()[m], 1e-4);
    any_at_limit = any_at_limit || std::abs(std::abs(in.torque[m]) - limit[m]) < 1e-3;
  }
  EXPECT_TRUE(any_at_limit);
}

TEST(UdpDriver, ASilentRobotIsReportedAndSentNothingButAnnounces) {
  FakeRobot robot;
  UdpRobotConfig c = driverConfig(robot.socket.localPort());
  c.announce_period = 0.02;
  UdpRobot driver(c);
  robot.send(driverEndpoint(driver));
  ASSERT_EQ(driver.read(0.2), ReadStatus::kOk);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(driver.read(0.01), ReadStatus::kSilent);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(waited, 0.05);
  // what the robot received while silent is a zero torque announce
  CassieUserIn in;
  ASSERT_TRUE(robot.receive(in));
  for (double t : in.torque) EXPECT_EQ(t, 0.0);
  EXPECT_GE(driver.counters().silent, 1u);
}

TEST(UdpDriver, RecoversWhenEitherSideRestarts) {
  UdpRobotSimConfig sc;
  sc.mode = RobotSimMode::kLockstep;
  int port = 0;
  std::uint64_t before = 0;
  {
    auto robot = std::make_unique<SimThread>(sc);
    port = robot->sim->port();
    UdpRobot driver(driverConfig(port));
    while (driver.read(0.05) != ReadStatus::kOk) {
    }
    for (int k = 0; k < 20; ++k) {
      driver.write();
      ASSERT_EQ(driver.read(0.1), ReadStatus::kOk);
    }
    // the driver restarts (a new process: a new port, its sequence numbers from 1 again)
    UdpRobot driver2(driverConfig(port));
    int k = 0;
    while (driver2.read(0.05) != ReadStatus::kOk && k++ < 20) {
    }
    for (int i = 0; i < 20; ++i) {
      driver2.write();
      ASSERT_EQ(driver2.read(0.1), ReadStatus::kOk) << i;
    }
    before = robot->sim->counters().packets_in;
    EXPECT_GT(before, 40u);
  }
  // the robot restarts on the same port: the driver follows its new sequence numbers
  sc.port = port;
  UdpRobot driver3(driverConfig(port));
  {
    UdpRobotSimConfig again = sc;
    UdpRobotSim sim(again);
    std::atomic<bool> stop{false};
    std::thread t([&] { sim.run(stop); });
    int k = 0;
    while (driver3.read(0.05) != ReadStatus::kOk && k++ < 20) {
    }
    int ok = 0;
    for (int i = 0; i < 20; ++i) {
      driver3.write();
      ok += driver3.read(0.1) == ReadStatus::kOk;
    }
    stop = true;
    t.join();
    EXPECT_EQ(ok, 20);
  }
}

// The whole hardware path without ROS: the shipped expert (the policy node's controller) acting
// every 60 ticks on the driver's state - encoders and IMU through the packets, the pelvis from the
// estimator - with the driver's PD law over UDP against the simulated robot in lockstep, started on
// the reference. The simulator's ground truth only judges.
TEST(UdpLoop, TheExpertWalksTenSecondsOnEstimatedStateThroughUdp) {
  UdpRobotSimConfig sc;
  sc.mode = RobotSimMode::kLockstep;
  sc.start = RobotSimStart::kReference;
  sc.reference_phase = 0;
  SimThread robot(sc);
  UdpRobot driver(driverConfig(robot.sim->port()));
  control::ImitationPolicyConfig pc;
  pc.policy_file = "config/policies/expert_mlp.yaml";
  control::ImitationPolicyController policy(pc);
  // the first reading (the announce found the robot): step 0 of the episode
  int k = 0;
  while (driver.read(0.05) != ReadStatus::kOk && k++ < 20) {
  }
  const int period = driver.ticksPerControlPeriod();
  double max_speed_error = 0.0, sum_sq = 0.0;
  int samples = 0;
  for (int tick = 0; tick < 20000; ++tick) {  // 10 s
    if (tick % period == 0) {
      sim::SensorSnapshot state = driver.sensors();
      state.step = static_cast<std::uint64_t>(tick / period);
      driver.command(policy.act(state));
      const sim::SensorSnapshot& truth = robot.sim->sim().sensors();
      const double e = std::hypot(state.pelvis_linear_velocity[0] - truth.pelvis_linear_velocity[0],
                                  state.pelvis_linear_velocity[1] - truth.pelvis_linear_velocity[1]);
      if (tick > 2000) {
        max_speed_error = std::max(max_speed_error, e);
        sum_sq += e * e;
        ++samples;
      }
      if (tick % 2000 == 0) {
        std::printf("t %5.2f  x %6.3f  z %5.3f  vx %6.3f est %6.3f  vy %6.3f est %6.3f\n", tick * 5e-4,
                    truth.pelvis_position[0], truth.pelvis_position[2], truth.pelvis_linear_velocity[0],
                    state.pelvis_linear_velocity[0], truth.pelvis_linear_velocity[1], state.pelvis_linear_velocity[1]);
      }
    }
    driver.write();
    ASSERT_EQ(driver.read(0.2), ReadStatus::kOk) << "tick " << tick;
  }
  const UdpRobotSimCounters c = robot.sim->counters();
  std::printf("distance %.2f m, lowest pelvis %.3f m, horizontal velocity error RMS %.3f max %.3f m/s\n", c.pelvis_x,
              c.min_pelvis_height, std::sqrt(sum_sq / std::max(1, samples)), max_speed_error);
  EXPECT_GT(c.min_pelvis_height, 0.6);  // never fell (an episode ends below 0.4 m; measured 0.89)
  EXPECT_GT(c.pelvis_x, 5.0);           // it walked (measured 7.30 m; on the truth 7.35 m)
  EXPECT_EQ(c.resets, 0u);
  // the estimate the policy acted on (after its first second, the start at rest converged)
  EXPECT_LT(std::sqrt(sum_sq / std::max(1, samples)), 0.08);  // measured 0.037 m/s
  EXPECT_LT(max_speed_error, 0.25);                           // measured 0.097 m/s
}
