// cassie_udp_sim: the project's CassieSim acting as Cassie behind Agility's UDP packets
// (cassie_user_in_t torques in, cassie_out_t state out), so a driver can be run against it over
// loopback exactly as it would face the robot.
//
//   cassie_udp_sim [--config config/udp_sim.yaml] [--bind ADDR] [--port N] [--mode lockstep|realtime]
//                  [--loss P] [--loss-seed N] [--delay-ticks N] [--sim-config FILE] [--start gantry|ground|reference]
//                  [--release-after S] [--sto-off]
//
// Arguments roslaunch appends to a <node> (__name:=..., __log:=...) are ignored, so a launch
// file can start it. Prints the counters once per print_period and exits cleanly on SIGINT /
// SIGTERM; SIGUSR1 toggles the SA switch (STO); SIGUSR2 (realtime) power-cycles the robot: 1 s
// off, then on again at its start, as a fallen robot is rebooted and set up again (the driver
// starts a new episode). Exit status 0 on a clean stop, 1 on a usage, configuration or socket
// error.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>

#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>
#include <vector>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/realtime.h"
#include "cassie_irl/hw/udp_robot_sim.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_toggle_sto{0};

void onStop(int) { g_stop.store(true); }
void onToggle(int) { g_toggle_sto.fetch_add(1); }
std::atomic<int> g_power_cycles{0};
void onPowerCycle(int) { g_power_cycles.fetch_add(1); }
constexpr double kPowerCycleOffSeconds = 1.0;  // longer than a driver's restart_silence (0.5 s)

// the counters and the simulator's ground truth as YAML (a test or a monitor reads it; the driver
// never sees the truth)
void writeSummary(const std::string& path, const hw::UdpRobotSim& robot, double seconds) {
  if (path.empty()) return;
  const hw::UdpRobotSimCounters c = robot.counters();
  std::ostringstream o;
  o << std::setprecision(9) << "pid: " << ::getpid() << "\nwall_s: " << seconds << "\nsim_s: " << robot.simTime()
    << "\nticks: " << c.ticks << "\npackets_in: " << c.packets_in << "\npackets_out: " << c.packets_out
    << "\nwrong_length: " << c.wrong_length << "\nout_of_order: " << c.out_of_order << "\nresyncs: " << c.resyncs
    << "\nlost_in: " << c.lost_in << "\nlost_out: " << c.lost_out << "\nheartbeat_trips: " << c.heartbeat_trips
    << "\nheartbeat_ticks: " << c.heartbeat_ticks << "\nsto_ticks: " << c.sto_ticks
    << "\nnan_commands: " << c.nan_commands << "\nlate_ticks: " << c.late_ticks << "\nstalls: " << c.stalls
    << "\nworst_late_s: " << c.worst_late << "\nresets: " << c.resets << "\npower_cycles: " << c.power_cycles
    << "\npelvis: [" << c.pelvis_x << ", " << c.pelvis_y << ", " << c.pelvis_z
    << "]\nmin_pelvis_height: " << (c.min_pelvis_height > 1e8 ? -1.0 : c.min_pelvis_height)
    << "\nfell_at_s: " << c.fell_at << "\n";
  try {
    writeFileAtomic(path, o.str());
  } catch (const std::exception& e) {
    std::cerr << "[cassie_udp_sim] could not write the summary: " << e.what() << std::endl;
  }
}

void printCounters(const hw::UdpRobotSim& robot, double seconds) {
  const hw::UdpRobotSimCounters c = robot.counters();
  std::cout << std::fixed << std::setprecision(1) << "[cassie_udp_sim] t " << robot.simTime() << " s (wall " << seconds
            << " s)  in " << c.packets_in << "  out " << c.packets_out << "  ticks " << c.ticks << "  wrong_length "
            << c.wrong_length << "  out_of_order " << c.out_of_order << "  lost_in " << c.lost_in << "  lost_out "
            << c.lost_out << "  heartbeat_trips " << c.heartbeat_trips << "  sto_ticks " << c.sto_ticks << "  nan "
            << c.nan_commands << "  late " << c.late_ticks << "  stalls " << c.stalls << "  resets " << c.resets
            << "  motors " << (robot.motorsEnabled() ? "on" : "STO") << "  peer " << robot.lastSender().toString()
            << "  pelvis " << c.pelvis_x << " " << c.pelvis_y << " " << c.pelvis_z << "  min height "
            << (c.min_pelvis_height > 1e8 ? 0.0 : c.min_pelvis_height) << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  // roslaunch appends __name:=x and __log:=y to a <node>'s arguments
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strncmp(argv[i], "__", 2) == 0) continue;
    args.push_back(argv[i]);
  }

  CLI::App app{
      "The project's CassieSim acting as Cassie behind Agility's UDP packets (cassie_user_in_t torques "
      "in, cassie_out_t state out): lockstep or realtime, STO, heartbeat, packet loss and delay injection"};
  std::string config_path = "config/udp_sim.yaml";
  std::string bind, mode, sim_config, start;
  int port = -1, delay_ticks = -1;
  long long loss_seed = -1;
  double loss = -1.0, release_after = -1.0;
  bool sto_off = false, wait_for_driver = false, realtime_priority = false;
  std::string summary, model, model_map;
  int reference_phase = -1;
  app.add_option("--config", config_path, "simulated robot config (YAML)")->capture_default_str();
  app.add_option("--bind", bind, "address to bind (default: the config's bind_address, 127.0.0.1)");
  app.add_option("--port", port, "UDP port (default: the config's, 25000; 0: ephemeral)")->check(CLI::Range(0, 65535));
  app.add_option("--mode", mode, "lockstep (one 0.5 ms step per packet) or realtime (2 kHz)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--loss", loss, "injected packet loss probability, each direction")->check(CLI::Range(0.0, 1.0));
  app.add_option("--loss-seed", loss_seed, "seed of the injected losses (default: the config's loss_seed, 1)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--delay-ticks", delay_ticks, "injected delay in 0.5 ms ticks, each direction")
      ->check(CLI::Range(0, 2000));
  app.add_option("--sim-config", sim_config, "CassieSim config (hence the model) to simulate");
  app.add_option("--start", start, "gantry, ground or reference")
      ->check(CLI::IsMember({"gantry", "ground", "reference"}));
  app.add_option("--release-after", release_after, "release the gantry after this many simulated seconds (0: never)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--reference-phase", reference_phase, "start reference: the reference sample to start on")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--wait-for-driver", wait_for_driver,
               "realtime: the robot's time starts with the first valid packet (frozen at its start before)");
  app.add_option("--model", model,
                 "simulate this Cassie MJCF (a robot, not a scene) instead of the sim config's model: one the project "
                 "did not write, adapted through --model-map");
  app.add_option("--model-map", model_map, "the name map of --model (config/models/menagerie_cassie_map.yaml)");
  app.add_option("--summary", summary,
                 "write the counters and the simulator's ground truth (pelvis, lowest height) to this YAML file "
                 "every print period and at exit");
  app.add_flag(
      "--realtime-priority", realtime_priority,
      "run the robot's loop with SCHED_FIFO priority 80 (needs CAP_SYS_NICE; warned and ignored when refused)");
  app.add_flag("--sto-off", sto_off,
               "start with Safe Torque Off engaged (SA switch off, radio channel 8 = -1): zero torque until "
               "SIGUSR1 enables the motors");
  if (auto exit_code = parseCommandLine(app, static_cast<int>(args.size()), args.data(), "cassie_udp_sim")) {
    return *exit_code;
  }

  try {
    hw::UdpRobotSimConfig config = hw::loadUdpRobotSimConfig(sim::resolvePath(config_path), &std::cout);
    if (!bind.empty()) config.bind_address = bind;
    if (port >= 0) config.port = port;
    if (!mode.empty()) config.mode = hw::parseRobotSimMode(mode);
    if (loss >= 0.0) config.loss = loss;
    if (loss_seed >= 0) config.loss_seed = static_cast<decltype(config.loss_seed)>(loss_seed);
    if (delay_ticks >= 0) config.delay_ticks = delay_ticks;
    if (!sim_config.empty()) config.sim_config = sim::resolvePath(sim_config);
    if (!start.empty()) config.start = hw::parseRobotSimStart(start);
    if (release_after >= 0.0) config.gantry_release_after = release_after;
    if (sto_off) config.motors_enabled = false;
    if (wait_for_driver) config.wait_for_driver = true;
    if (!model.empty()) config.model = model;
    if (!model_map.empty()) config.model_map = model_map;
    if (reference_phase >= 0) config.reference_phase = reference_phase;

    hw::UdpRobotSim robot(config, &std::cout);
    std::cout << "[cassie_udp_sim] listening on " << config.bind_address << ":" << robot.port() << ", "
              << hw::toString(config.mode) << ", start " << hw::toString(config.start) << ", loss " << config.loss
              << ", delay " << config.delay_ticks << " ticks, motors "
              << (robot.motorsEnabled() ? "enabled" : "off (STO)") << std::endl;

    struct sigaction sa {};
    sa.sa_handler = onStop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    sa.sa_handler = onToggle;
    sigaction(SIGUSR1, &sa, nullptr);
    sa.sa_handler = onPowerCycle;
    sigaction(SIGUSR2, &sa, nullptr);

    std::thread loop([&] {
      std::string why;
      if (realtime_priority && !setRealtimePriority(kLoopPriority, &why)) {
        std::cerr << "[cassie_udp_sim] SCHED_FIFO refused (" << why << "): the loop runs at normal priority\n";
      }
      robot.run(g_stop);
    });
    const auto t0 = std::chrono::steady_clock::now();
    auto next_print = t0 + std::chrono::duration<double>(config.print_period);
    int toggles_seen = 0, power_cycles_seen = 0;
    while (!g_stop.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const int cycles = g_power_cycles.load();
      if (cycles != power_cycles_seen) {
        power_cycles_seen = cycles;
        if (config.mode == hw::RobotSimMode::kRealtime) {
          robot.powerCycle(kPowerCycleOffSeconds);
          std::cout << "[cassie_udp_sim] power cycle: off for " << kPowerCycleOffSeconds
                    << " s, then on again at the start" << std::endl;
        } else {
          std::cout << "[cassie_udp_sim] SIGUSR2 ignored: a power cycle needs --mode realtime (in lockstep "
                       "the driver sets the pace)"
                    << std::endl;
        }
      }
      const int toggles = g_toggle_sto.load();
      if (toggles != toggles_seen) {
        if ((toggles - toggles_seen) % 2 != 0) robot.setMotorsEnabled(!robot.motorsEnabled());
        toggles_seen = toggles;
        std::cout << "[cassie_udp_sim] SA switch: motors " << (robot.motorsEnabled() ? "enabled" : "off (STO)")
                  << std::endl;
      }
      const auto now = std::chrono::steady_clock::now();
      if (config.print_period > 0.0 && now >= next_print) {
        printCounters(robot, std::chrono::duration<double>(now - t0).count());
        writeSummary(summary, robot, std::chrono::duration<double>(now - t0).count());
        next_print += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(config.print_period));
      }
    }
    loop.join();
    printCounters(robot, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    writeSummary(summary, robot, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::cout << "[cassie_udp_sim] stopped" << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[cassie_udp_sim] error: " << e.what() << std::endl;
    return 1;
  }
}
