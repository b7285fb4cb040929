// The UDP driver's 2 kHz loop against the simulated robot in realtime, over loopback, with the
// shipped expert walking on the driver's estimated state (the policy evaluated in the loop's thread
// every 60 ticks, as the policy node would answer each state): period jitter and worst lateness of
// the ticks, the loop's work per tick (reading in -> torque out), the link's round trip (torque
// packet sent -> the robot's reading that acknowledges it) and the estimator's cost per tick, from
// one run. Prints a table; --seconds sets the length. --realtime-priority puts both loops (one
// process) under SCHED_FIFO: on the 2-vCPU development VM that made things worse (the robot fell;
// without it it walked), so it is off by default. --out FILE.yaml writes the figures too.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "bench_record.h"
#include "cassie_irl/common/cli.h"
#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/hw/udp_robot.h"
#include "cassie_irl/hw/udp_robot_sim.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double m = 0.0, s = 0.0;
  for (double x : v) m += x;
  m /= v.size();
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

}  // namespace

int main(int argc, char** argv) {
  bench::Record record("bench_driver", argc, argv);
  CLI::App app{"The UDP driver's 2 kHz loop against cassie_udp_sim's robot (realtime, loopback), the expert walking"};
  double seconds = 10.0;
  bool fifo = false, lockstep = false;
  std::string model, model_map = "config/models/menagerie_cassie_map.yaml";
  std::string policy_file = "config/policies/expert_mlp.yaml";
  app.add_option("--seconds", seconds, "robot time to run")->capture_default_str();
  app.add_option("--model", model, "simulate this Cassie MJCF (one the project did not write) through --model-map");
  app.add_option("--model-map", model_map, "the name map of --model")->capture_default_str();
  app.add_option("--policy", policy_file, "the imitation policy acting (cassie_irl_mlp_v1 with action_scale)")
      ->capture_default_str();
  app.add_flag("--lockstep", lockstep,
               "the simulated robot in lockstep (one step per packet: timing-free, the walk only)");
  app.add_flag("--realtime-priority", fifo, "SCHED_FIFO for both loops (needs CAP_SYS_NICE)");
  if (auto code = parseCommandLine(app, argc, argv, "bench_driver")) return *code;

  hw::UdpRobotSimConfig sc;
  sc.port = 0;
  sc.mode = lockstep ? hw::RobotSimMode::kLockstep : hw::RobotSimMode::kRealtime;
  sc.model = model;
  if (!model.empty()) sc.model_map = model_map;
  sc.start = hw::RobotSimStart::kReference;
  sc.wait_for_driver = true;
  hw::UdpRobotSim robot(sc);
  std::atomic<bool> stop{false};
  auto priority = [&] {
    if (!fifo) return;
    sched_param sp{};
    sp.sched_priority = 80;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0) std::fprintf(stderr, "SCHED_FIFO refused\n");
  };
  std::thread sim_thread([&] {
    priority();
    robot.run(stop);
  });

  hw::UdpRobotConfig dc;
  dc.bind_port = 0;
  dc.robot_port = robot.port();
  hw::UdpRobot driver(dc);
  control::ImitationPolicyConfig pc;
  pc.policy_file = policy_file;
  control::ImitationPolicyController policy(pc);
  priority();

  while (driver.read(0.05) != hw::ReadStatus::kOk) {
  }
  const int period = driver.ticksPerControlPeriod();
  const long ticks = static_cast<long>(seconds * 2000.0);
  std::vector<double> interval, work, policy_us, estimator, rtt;
  interval.reserve(ticks);
  work.reserve(ticks);
  estimator.reserve(ticks);
  long silent = 0;
  Clock::time_point last = Clock::now();
  for (long k = 0; k < ticks; ++k) {
    const hw::ReadStatus s = driver.read(0.01);
    const Clock::time_point t0 = Clock::now();
    if (s == hw::ReadStatus::kSilent) {
      ++silent;
      continue;
    }
    interval.push_back(std::chrono::duration<double, std::micro>(t0 - last).count());
    last = t0;
    estimator.push_back(driver.lastEstimatorMicros());
    if (k % period == 0) {
      sim::SensorSnapshot state = driver.sensors();
      state.step = static_cast<std::uint64_t>(k / period);
      const Clock::time_point p0 = Clock::now();
      driver.command(policy.act(state));
      policy_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - p0).count());
    }
    driver.write();
    work.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    if (k % 2000 == 0) {
      hw::RobotInterface::LinkFigures f;
      driver.takeLinkFigures(f);
      rtt.insert(rtt.end(), f.round_trip_us.begin(), f.round_trip_us.end());
    }
  }
  hw::RobotInterface::LinkFigures f;
  driver.takeLinkFigures(f);
  rtt.insert(rtt.end(), f.round_trip_us.begin(), f.round_trip_us.end());
  stop = true;
  sim_thread.join();
  const hw::UdpRobotSimCounters c = robot.counters();
  double late_max = 0.0;
  for (double i : interval) late_max = std::max(late_max, i - 500.0);
  std::printf(
      "bench_driver: %s, %.1f s of robot time (%s, model %s), %zu ticks, %ld silent reads, realtime priority %s\n",
      policy_file.c_str(), seconds, lockstep ? "lockstep" : "realtime", model.empty() ? "the project's" : model.c_str(),
      interval.size(), silent, fifo ? "on" : "off");
  std::printf(
      "  robot: walked %.2f m, lowest pelvis %.3f m (fell at %.2f s; < 0: never), %llu late ticks of the simulator\n",
      c.pelvis_x, c.min_pelvis_height, c.fell_at, static_cast<unsigned long long>(c.late_ticks));
  std::printf("  %-34s %10s %10s %10s\n", "figure (us)", "median", "p99", "max");
  record.note("run", policy_file + ", " + (lockstep ? "lockstep" : "realtime") + ", model " +
                         (model.empty() ? "the project's" : model) + ", realtime priority " + (fifo ? "on" : "off"));
  record.figure("robot_seconds", seconds, "s of robot time");
  record.figure("ticks", static_cast<double>(interval.size()), "ticks");
  record.figure("silent_reads", static_cast<double>(silent), "reads");
  record.figure("walked_m", c.pelvis_x, "m");
  record.figure("fell_at_s", c.fell_at, "s (< 0: never)");
  record.figure("simulator_late_ticks", static_cast<double>(c.late_ticks), "ticks");
  auto row = [&record](const char* name, const std::vector<double>& v) {
    const double mx = v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
    std::printf("  %-34s %10.1f %10.1f %10.1f\n", name, pct(v, 0.5), pct(v, 0.99), mx);
    std::string key(name);
    key = key.substr(0, key.find(" ("));
    std::string id;  // "PD law + torque packet out" -> "pd_law_torque_packet_out"
    for (const char ch : key) {
      if (std::isalnum(static_cast<unsigned char>(ch)))
        id += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      else if (!id.empty() && id.back() != '_')
        id += '_';
    }
    key = id;
    record.figure(key + "_median_us", pct(v, 0.5), "us");
    record.figure(key + "_p99_us", pct(v, 0.99), "us");
    record.figure(key + "_max_us", mx, "us");
  };
  row("tick period", interval);
  std::printf("  %-34s %10.1f\n", "tick period jitter (std)", stddev(interval));
  std::printf("  %-34s %10.1f\n", "worst lateness (period - 500 us)", late_max);
  row("PD law + torque packet out", work);
  row("estimator update (per reading)", estimator);
  row("policy (every 60th tick)", policy_us);
  row("link round trip (UDP)", rtt);
  record.figure("tick_period_jitter_us", stddev(interval), "us (std)");
  record.figure("worst_lateness_us", late_max, "us (period - 500 us)");
  return record.write() ? 0 : 1;
}
