// Generates a reference trajectory: gait parameters -> task-space targets -> full-body IK.
//
//   make_gait [config/gait/walk.yaml] [--out config/gait/walk.traj] [--model urdf/cassie.xml]
#include <iomanip>
#include <iostream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/gait/cassie_ik.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

int main(int argc, char** argv) {
  try {
    std::string params_path = sim::resolvePath("config/gait/walk.yaml");
    std::string out, model = sim::resolvePath("urdf/cassie.xml");
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--out" && i + 1 < argc) out = argv[++i];
      else if (a == "--model" && i + 1 < argc) model = argv[++i];
      else if (a == "-h" || a == "--help") {
        std::cout << "usage: make_gait [params.yaml] [--out FILE.traj] [--model MJCF]\n";
        return 0;
      } else params_path = a;
    }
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
    std::cout << std::fixed << std::setprecision(4)
              << "[make_gait] wrote " << out << ": " << traj.size() << " samples, cycle "
              << traj.period() << " s, stride " << traj.forward_progression << " m/cycle ("
              << traj.forward_progression / traj.period() << " m/s), pelvis height " << zmin << "-"
              << zmax << " m\n"
              << "  IK: all converged " << std::boolalpha << rep.all_converged << ", within limits "
              << rep.within_limits << std::scientific << std::setprecision(1) << ", worst foot error "
              << rep.max_foot_error * 1e3 << " mm, sole/heading " << rep.max_foot_orientation_error
              << " rad, loop gap " << rep.max_loop_violation * 1e3 << " mm\n"
              << "  PD feed-forward " << (params.pd_feedforward ? "on" : "off") << std::fixed
              << std::setprecision(1) << ": largest inverse-dynamics torque " << rep.max_feedforward_torque
              << " N m, largest unsupplied residual " << rep.max_dynamics_residual << "\n";
    return rep.all_converged && rep.within_limits ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "[make_gait] error: " << e.what() << "\n";
    return 1;
  }
}
