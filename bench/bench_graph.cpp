// The ROS graph's cost, in one run (started by launch/bench_graph.launch, which runs sim_bridge
// and policy as nodes over TCPROS or as nodelets in one manager):
//   lockstep  control steps per second of the graph (sim_bridge + policy) against the same loop
//             in-process without ROS (CassieSim + the same controller), their ratio, and the
//             round trip state -> PD target measured by sim_bridge (median, p99)
//   realtime  the PD-loop rate, the state rate, tick jitter and worst lateness over ~seconds
// Figures are printed (and written to the file of the ~out parameter, bench/bench_record.h);
// nothing is asserted.
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <mutex>

#include "bench_record.h"
#include "cassie_irl/control/controller_factory.h"
#include "cassie_irl/ros/conversions.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

struct Collected {
  std::mutex mutex;
  std::uint64_t states = 0;
  Clock::time_point t0, t1;
  std::uint64_t warmup = 100, steps = 2000;
  std::vector<BridgeStats> stats;
  bool measuring = false;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  bench::Record record("bench_graph", argc, argv);
  ros::init(argc, argv, "bench_graph");
  ros::NodeHandle nh, pnh("~");
  std::string out;
  pnh.param("out", out, out);
  if (!out.empty()) record.setPath(out);
  std::string policy_mode = "hold";
  std::string mode = "lockstep", transport = "tcpros", sim_config = "config/sim.yaml",
              stats_topic = "/sim_bridge/stats";
  int warmup = 100, steps = 2000;
  double seconds = 5.0;
  pnh.param("mode", mode, mode);
  pnh.param("policy_mode", policy_mode, policy_mode);
  pnh.param("transport", transport, transport);
  pnh.param("sim_config", sim_config, sim_config);
  pnh.param("stats_topic", stats_topic, stats_topic);
  pnh.param("warmup", warmup, warmup);
  pnh.param("steps", steps, steps);
  pnh.param("seconds", seconds, seconds);

  Collected c;
  c.warmup = static_cast<std::uint64_t>(warmup);
  c.steps = static_cast<std::uint64_t>(steps);
  ros::Subscriber state_sub = nh.subscribe<CassieState>(
      "state", 100,
      [&](const CassieState::ConstPtr&) {
        std::lock_guard<std::mutex> lock(c.mutex);
        ++c.states;
        if (c.states == c.warmup) {
          c.t0 = Clock::now();
          c.measuring = true;
        }
        if (c.states == c.warmup + c.steps) {
          c.t1 = Clock::now();
          c.measuring = false;
        }
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::Subscriber stats_sub = nh.subscribe<BridgeStats>(stats_topic, 10, [&](const BridgeStats::ConstPtr& s) {
    std::lock_guard<std::mutex> lock(c.mutex);
    if (c.measuring || mode == "realtime") c.stats.push_back(*s);
  });
  ros::AsyncSpinner spinner(1);
  spinner.start();

  std::cout << std::fixed << std::setprecision(1);
  if (mode == "realtime") {
    // skip the first stats window (start-up), then collect ~seconds of windows
    ros::WallDuration(1.5).sleep();
    {
      std::lock_guard<std::mutex> lock(c.mutex);
      c.stats.clear();
    }
    ros::WallDuration(seconds + 0.2).sleep();
    std::lock_guard<std::mutex> lock(c.mutex);
    double w = 0, phys = 0, ctrl = 0, jit = 0, late = 0;
    for (const BridgeStats& s : c.stats) {
      w += s.window_s;
      phys += s.physics_rate_hz * s.window_s;
      ctrl += s.control_rate_hz * s.window_s;
      jit = std::max(jit, s.tick_jitter_us);
      late = std::max(late, s.tick_late_max_us);
    }
    std::cout << "bench_graph realtime (" << transport << "), " << c.stats.size() << " windows, " << w << " s\n"
              << "  PD loop      " << phys / std::max(w, 1e-9) << " Hz (configured 2000)\n"
              << "  state stream " << ctrl / std::max(w, 1e-9) << " Hz (configured 33.3)\n"
              << "  tick period jitter (std, worst window) " << jit << " us\n"
              << "  worst tick lateness " << late << " us\n";
    record.note("mode", "realtime, " + transport + ", " + std::to_string(c.stats.size()) + " stats windows");
    record.figure("realtime_pd_loop_hz", phys / std::max(w, 1e-9), "Hz (configured 2000)");
    record.figure("realtime_state_hz", ctrl / std::max(w, 1e-9), "Hz (configured 33.3)");
    record.figure("realtime_tick_jitter_us", jit, "us (std, worst window)");
    record.figure("realtime_worst_tick_late_us", late, "us");
    ros::shutdown();
    return record.write() ? 0 : 1;
  }

  // lockstep: the graph first (the bridge stops after warmup + steps), then in-process
  while (ros::ok()) {
    {
      std::lock_guard<std::mutex> lock(c.mutex);
      if (c.states >= c.warmup + c.steps) break;
    }
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(1.2).sleep();  // the last stats window
  double graph_rate = 0.0, rt_median = 0.0, rt_p99 = 0.0;
  std::uint64_t missed = 0, samples = 0;
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    if (c.states < c.warmup + c.steps) {
      std::cerr << "bench_graph: only " << c.states << " states arrived; is sim_bridge running?\n";
      return 1;
    }
    graph_rate = c.steps / std::chrono::duration<double>(c.t1 - c.t0).count();
    std::vector<double> medians;
    for (const BridgeStats& s : c.stats) {
      if (s.round_trip_samples == 0) continue;
      medians.push_back(s.round_trip_median_us);
      rt_p99 = std::max(rt_p99, s.round_trip_p99_us);
      samples += s.round_trip_samples;
      missed = s.missed_steps;
    }
    rt_median = median(medians);
  }

  sim::SimConfig config = sim::loadSimConfig(sim::resolvePath(sim_config));
  sim::CassieSim cassie(config);
  cassie.reset();
  // the same controller the policy node runs, so the ratio isolates the graph's cost
  control::ControllerSpec spec;
  spec.mode = policy_mode;
  spec.standing = config.standing;
  const std::unique_ptr<control::Controller> made = control::makeController(spec);
  control::Controller& controller = *made;
  for (int i = 0; i < warmup; ++i) {
    cassie.setTargetSafe(controller.act(cassie.sensors()));
    cassie.stepControl();
  }
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    cassie.setTargetSafe(controller.act(cassie.sensors()));
    cassie.stepControl();
  }
  const double inproc_rate = steps / std::chrono::duration<double>(Clock::now() - t0).count();

  std::cout << "bench_graph lockstep (" << transport << "), " << steps << " control steps after " << warmup
            << " warm-up\n"
            << "  graph (sim_bridge + policy)  " << graph_rate << " control steps/s\n"
            << "  in-process (no ROS)          " << inproc_rate << " control steps/s\n"
            << std::setprecision(3) << "  ratio graph / in-process     " << graph_rate / inproc_rate << "\n"
            << std::setprecision(1) << "  round trip state -> PD target: median " << rt_median << " us, p99 " << rt_p99
            << " us (worst 1 s window; " << samples << " samples)\n"
            << "  missed steps " << missed << "\n";
  record.note("mode", "lockstep, " + transport + ", policy " + policy_mode + ", " + std::to_string(steps) +
                          " control steps after " + std::to_string(warmup) + " warm-up");
  record.figure("lockstep_graph_steps_per_s", graph_rate, "control steps/s");
  record.figure("lockstep_in_process_steps_per_s", inproc_rate, "control steps/s");
  record.figure("lockstep_ratio_graph_over_in_process", graph_rate / inproc_rate, "x");
  record.figure("round_trip_median_us", rt_median, "us");
  record.figure("round_trip_p99_us", rt_p99, "us (worst 1 s window)");
  record.figure("missed_steps", static_cast<double>(missed), "steps");
  ros::shutdown();
  return record.write() ? 0 : 1;
}
