// The main job for now: Cassie held on the gantry under standing PD targets, then released on
// the configured terrain. Prints a summary and writes a results folder (summary.yaml, trace.csv).
//
//   cassie_run [RUN_CONFIG.yaml] [--terrain NAME] [--seed N] [--controller stand|fixed] [--out DIR]
//
// RUN_CONFIG defaults to config/cassie_run.yaml (package-relative); --out defaults to the run
// config's results_dir/run-<UTC time>. `cassie_run --help` lists every option with its default.
// Exit status: 0 success (standing or fallen: see the summary), 1 usage or configuration error
// (bad option, missing or invalid file), 2 the simulation went unstable.
#include <yaml-cpp/yaml.h>

#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/control/standing_controller.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace fs = std::filesystem;
using namespace cassie_irl;

namespace {

struct Push {
  double time = 0.0;              // s after release
  double duration = 0.2;          // s
  std::array<double, 3> force{};  // N, world frame, at the pelvis
};

struct RunConfig {
  std::string controller = "stand";  // stand (balancing controller) | fixed (standing PD targets)
  std::vector<Push> pushes;
  std::string sim_config = "config/sim.yaml";
  double gantry_seconds = 2.0;
  double released_seconds = 10.0;
  double fall_height = 0.55;
  std::string results_dir = "results";
};

RunConfig loadRunConfig(const std::string& path) {
  RunConfig c;
  const YAML::Node n = loadYamlFile(path, "run config");
  checkKeys(n,
            {"controller", "pushes", "sim_config", "gantry_seconds", "released_seconds", "fall_height", "results_dir"},
            path);
  readKey(n, "controller", c.controller, path);
  if (c.controller != "stand" && c.controller != "fixed") {
    throw ConfigError("run config '" + path + "': controller must be 'stand' or 'fixed', got '" + c.controller + "'");
  }
  if (n["pushes"] && !n["pushes"].IsSequence()) {
    throw ConfigError("run config '" + path + "': pushes must be a list of {time, duration, force: [x, y, z]}");
  }
  for (std::size_t i = 0; n["pushes"] && i < n["pushes"].size(); ++i) {
    const YAML::Node p = n["pushes"][i];
    const std::string where = "pushes[" + std::to_string(i) + "].";
    checkKeys(p, {"time", "duration", "force"}, path, where);
    if (!p["time"] || !p["force"])
      throw ConfigError("run config '" + path + "': " + where + "time and force are required");
    Push push;
    readKey(p, "time", push.time, path, nullptr, where);
    readKey(p, "duration", push.duration, path, nullptr, where);
    std::vector<double> force;
    readKey(p, "force", force, path, nullptr, where);
    if (force.size() != 3) throw ConfigError("run config '" + path + "': " + where + "force must be [x, y, z] (N)");
    requireRange(push.time, 0.0, 1e6, path, where + "time", "s");
    requireAbove(push.duration, 0.0, 60.0, path, where + "duration", "s");
    for (int k = 0; k < 3; ++k) {
      requireRange(force[k], -1e4, 1e4, path, where + "force[" + std::to_string(k) + "]", "N");
      push.force[k] = force[k];
    }
    c.pushes.push_back(push);
  }
  readKey(n, "sim_config", c.sim_config, path);
  readKey(n, "gantry_seconds", c.gantry_seconds, path);
  readKey(n, "released_seconds", c.released_seconds, path);
  readKey(n, "fall_height", c.fall_height, path);
  readKey(n, "results_dir", c.results_dir, path);
  requireRange(c.gantry_seconds, 0.0, 3600.0, path, "gantry_seconds", "s");
  requireRange(c.released_seconds, 0.0, 36000.0, path, "released_seconds", "s");
  requireRange(c.fall_height, 0.0, 2.0, path, "fall_height", "m");
  return c;
}

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  std::ostringstream s;
  s << std::put_time(std::gmtime(&t), "%Y%m%d-%H%M%S");
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The main job for now: Cassie held on the gantry under standing PD targets, then released on the "
      "configured terrain. Prints a summary and writes a results folder (summary.yaml, trace.csv).",
      "cassie_run"};
  app.footer("Exit status: 0 success, 1 usage or configuration error, 2 the simulation went unstable.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string config_path = "config/cassie_run.yaml", terrain_name, out_name, controller_name;
  std::uint64_t seed_value = 0;
  CLI::Option* config_opt =
      app.add_option("run_config", config_path, "run config (package-relative when defaulted)")->capture_default_str();
  CLI::Option* terrain_opt = app.add_option("--terrain", terrain_name, "terrain (default: the sim config's)");
  CLI::Option* seed_opt = app.add_option("--seed", seed_value, "terrain seed (default: the sim config's)");
  CLI::Option* controller_opt =
      app.add_option("--controller", controller_name,
                     "after the release: stand (the balancing standing controller) or fixed (the standing PD "
                     "targets) (default: the run config's, else stand)");
  CLI::Option* out_opt =
      app.add_option("--out", out_name, "results folder (default: the run config's results_dir/run-<UTC time>)");
  if (const auto status = parseCommandLine(app, argc, argv, "cassie_run")) return *status;
  try {
    if (!config_opt->count()) config_path = sim::resolvePath(config_path);
    std::optional<std::string> terrain, out_dir, controller;
    std::optional<std::uint64_t> seed;
    if (terrain_opt->count()) terrain = terrain_name;
    if (seed_opt->count()) seed = seed_value;
    if (controller_opt->count()) controller = controller_name;
    if (out_opt->count()) out_dir = out_name;
    RunConfig run = loadRunConfig(config_path);
    if (controller) {
      if (*controller != "stand" && *controller != "fixed") throw ConfigError("--controller must be stand or fixed");
      run.controller = *controller;
    }
    sim::SimConfig sc = sim::loadSimConfig(sim::resolvePath(run.sim_config), &std::cout);
    if (terrain) sc.terrain = *terrain, sim::terrainFromName(*terrain);
    if (seed) sc.terrain_seed = *seed;

    const auto wall0 = std::chrono::steady_clock::now();
    sim::CassieSim sim(sc);
    const fs::path dir =
        out_dir ? fs::path(*out_dir) : fs::path(sim::resolvePath(run.results_dir)) / ("run-" + timestamp());
    std::error_code dir_error;
    fs::create_directories(dir, dir_error);
    if (dir_error) throw IoError("cannot create the results folder '" + dir.string() + "': " + dir_error.message());
    AtomicFileWriter trace_file((dir / "trace.csv").string());
    std::ostream& trace = trace_file.stream();
    trace << "time,on_gantry,pelvis_x,pelvis_y,pelvis_z,com_x,com_y,com_z,left_fz,right_fz,"
             "max_motor_error\n";

    const sim::MotorCommand stand = sim.standingTarget();
    sim.setTarget(stand);
    std::unique_ptr<control::StandingController> balance;
    if (run.controller == "stand") balance = std::make_unique<control::StandingController>();
    double min_z = 1e9, max_z = -1e9;
    const double dt_control = sc.control_steps * sim.physicsTimestep();
    const int gantry_steps = static_cast<int>(std::round(run.gantry_seconds / dt_control));
    const int free_steps = static_cast<int>(std::round(run.released_seconds / dt_control));
    double gantry_max_error = 0.0, released_at = -1.0, fell_at = -1.0;
    bool unstable = false;
    std::uint64_t physics_steps = 0;
    for (int k = 0; k < gantry_steps + free_steps; ++k) {
      if (k == gantry_steps) {
        sim.releaseGantry();
        released_at = sim.sensors().time;
      }
      // pushes at the pelvis, timed from the release
      mjtNum* f = sim.data()->xfrc_applied + 6 * sim.index().pelvis_body;
      for (int a = 0; a < 3; ++a) f[a] = 0.0;
      if (released_at >= 0) {
        const double since = sim.sensors().time - released_at;
        for (const Push& p : run.pushes) {
          if (since >= p.time && since < p.time + p.duration) {
            for (int a = 0; a < 3; ++a) f[a] += p.force[a];
          }
        }
      }
      if (balance && released_at >= 0) sim.setTarget(balance->act(sim.sensors()));
      if (sim.stepControl() != sim::StepStatus::kOk) {
        unstable = true;
        std::cerr << "[cassie_run] " << sim.lastError() << "\n";
        break;
      }
      physics_steps += sc.control_steps;
      const sim::SensorSnapshot& s = sim.sensors();
      double err = 0.0;
      for (std::size_t m = 0; m < model::kNumMotors; ++m) {
        err = std::max(err, std::abs(s.q[model::kMotorToJoint[m]] - stand.q[m]));
      }
      if (s.on_gantry) gantry_max_error = std::max(gantry_max_error, err);
      if (!s.on_gantry && s.time - released_at > 1.0) {
        min_z = std::min(min_z, s.pelvis_position[2]);
        max_z = std::max(max_z, s.pelvis_position[2]);
      }
      trace << s.time << "," << s.on_gantry << "," << s.pelvis_position[0] << "," << s.pelvis_position[1] << ","
            << s.pelvis_position[2] << "," << s.com_position[0] << "," << s.com_position[1] << "," << s.com_position[2]
            << "," << s.foot_wrench[0][2] << "," << s.foot_wrench[1][2] << "," << err << "\n";
      if (!s.on_gantry && s.pelvis_position[2] < run.fall_height) {
        fell_at = s.time;
        break;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double stayed_up =
        released_at < 0 ? 0.0 : (fell_at < 0 ? sim.sensors().time - released_at : fell_at - released_at);

    YAML::Emitter y;
    y << YAML::BeginMap;
    y << YAML::Key << "terrain" << YAML::Value << sim::terrainName(sim.terrain());
    y << YAML::Key << "terrain_seed" << YAML::Value << sc.terrain_seed;
    y << YAML::Key << "controller" << YAML::Value
      << (balance ? "stand (balancing standing controller)" : "fixed standing PD targets (published gains)");
    y << YAML::Key << "pushes" << YAML::Value << static_cast<int>(run.pushes.size());
    y << YAML::Key << "pelvis_height_range_m" << YAML::Value << YAML::Flow << std::vector<double>{min_z, max_z};
    y << YAML::Key << "gantry_seconds" << YAML::Value << run.gantry_seconds;
    y << YAML::Key << "gantry_max_motor_error_rad" << YAML::Value << gantry_max_error;
    y << YAML::Key << "released_at_s" << YAML::Value << released_at;
    y << YAML::Key << "fell" << YAML::Value << (fell_at >= 0);
    y << YAML::Key << "stayed_up_after_release_s" << YAML::Value << stayed_up;
    y << YAML::Key << "unstable" << YAML::Value << unstable;
    y << YAML::Key << "mujoco_warnings" << YAML::Value << model::describeWarnings(sim.data());
    y << YAML::Key << "physics_steps" << YAML::Value << physics_steps;
    y << YAML::Key << "wall_seconds" << YAML::Value << wall;
    y << YAML::Key << "realtime_factor" << YAML::Value << physics_steps * sim.physicsTimestep() / wall;
    y << YAML::EndMap;
    trace_file.commit();
    writeFileAtomic((dir / "summary.yaml").string(), std::string(y.c_str()) + "\n");

    std::cout << "\n== cassie_run: " << sim::terrainName(sim.terrain()) << " terrain (seed " << sc.terrain_seed
              << ") ==\n"
              << "  gantry " << run.gantry_seconds << " s: max motor error " << std::fixed << std::setprecision(4)
              << gantry_max_error << " rad\n"
              << "  released under " << (balance ? "the balancing standing controller" : "fixed standing PD targets")
              << " with " << run.pushes.size() << " pushes: " << (fell_at >= 0 ? "fell after " : "stayed up for ")
              << std::setprecision(2) << stayed_up << " s";
    if (max_z > 0) std::cout << ", pelvis height " << std::setprecision(3) << min_z << "-" << max_z << " m";
    std::cout << "\n"
              << "  " << physics_steps << " physics steps in " << wall << " s wall ("
              << physics_steps * sim.physicsTimestep() / wall << "x real time)\n"
              << "  results: " << dir.string() << "\n";
    return unstable ? 2 : 0;
  } catch (const std::exception& e) {
    std::cerr << "[cassie_run] error: " << e.what() << "\n";
    return 1;
  }
}
