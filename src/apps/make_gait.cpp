// Generates a reference trajectory: gait parameters -> task-space targets -> full-body IK.
//
//   make_gait [PARAMS.yaml] [--out FILE.traj] [--model MJCF]
//
// PARAMS defaults to config/gait/walk.yaml and --model to urdf/cassie.xml (package-relative when
// defaulted); --out defaults to PARAMS with its extension replaced by .traj. `make_gait --help`
// lists every option with its default.
// Exit status: 0 success, 1 usage or configuration error (bad option, missing or invalid file),
// 2 the trajectory was written but the IK did not converge everywhere or left the joint limits.
#include <iomanip>
#include <iostream>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/gait/cassie_ik.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

int main(int argc, char** argv) {
  CLI::App app{"Generates a reference trajectory: gait parameters -> task-space targets -> full-body IK.", "make_gait"};
  app.footer(
      "Exit status: 0 success, 1 usage or configuration error, 2 the IK did not converge everywhere or left "
      "the joint limits (the trajectory is still written).");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string params_path = "config/gait/walk.yaml";
  std::string out, model = "urdf/cassie.xml";
  CLI::Option* params_opt =
      app.add_option("params", params_path, "gait parameters (package-relative when defaulted)")->capture_default_str();
  app.add_option("--out", out, "trajectory file to write (default: PARAMS with the extension .traj)");
  CLI::Option* model_opt = app.add_option("--model", model, "MJCF model for the IK (package-relative when defaulted)")
                               ->capture_default_str();
  if (const auto status = parseCommandLine(app, argc, argv, "make_gait")) return *status;
  try {
    if (!params_opt->count()) params_path = sim::resolvePath(params_path);
    if (!model_opt->count()) model = sim::resolvePath(model);
    if (out.empty()) out = params_path.substr(0, params_path.rfind('.')) + ".traj";
    std::cout << "[make_gait] gait parameters " << params_path << "\n";
    const gait::GaitParams params = gait::loadGaitParams(params_path, &std::cout);
    const gait::CassieIk ik(model);
    gait::ReferenceReport rep;
    const gait::ReferenceTrajectory traj = gait::buildReference(params, ik, &rep);
    traj.save(out);
    double zmin = 1e9, zmax = -1e9;
    for (const auto& s : traj.samples) {
      zmin = std::min(zmin, s.qpos(2));
      zmax = std::max(zmax, s.qpos(2));
    }
    std::cout << std::fixed << std::setprecision(4) << "[make_gait] wrote " << out << ": " << traj.size()
              << " samples, cycle " << traj.period() << " s, stride " << traj.forward_progression << " m/cycle ("
              << traj.forward_progression / traj.period() << " m/s), pelvis height " << zmin << "-" << zmax << " m\n"
              << "  IK: all converged " << std::boolalpha << rep.all_converged << ", within limits "
              << rep.within_limits << std::scientific << std::setprecision(1) << ", worst foot error "
              << rep.max_foot_error * 1e3 << " mm, sole/heading " << rep.max_foot_orientation_error << " rad, loop gap "
              << rep.max_loop_violation * 1e3 << " mm\n"
              << "  PD feed-forward " << (params.pd_feedforward ? "on" : "off") << std::fixed << std::setprecision(1)
              << ": largest inverse-dynamics torque " << rep.max_feedforward_torque
              << " N m, largest unsupplied residual " << rep.max_dynamics_residual << "\n";
    return rep.all_converged && rep.within_limits ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "[make_gait] error: " << e.what() << "\n";
    return 1;
  }
}
