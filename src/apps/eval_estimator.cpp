// Runs the shipped expert walking in CassieSim with the contact-aided invariant EKF fed at every
// physics tick (2 kHz) with the simulated IMU and encoders only, and compares the estimate with the
// simulator's ground truth: tilt (roll/pitch) and yaw error, world velocity error per axis, height
// error, horizontal position drift, contact agreement with the simulator's foot force.
//
//   eval_estimator [--seconds 60] [--noise on|off] [--seed 1] [--closed-loop]
//                  [--policy config/policies/expert_mlp.yaml] [--config config/estimator.yaml]
//                  [--trace FILE.csv] [--out SUMMARY.yaml]
//
// --closed-loop gives the policy the estimate instead of the truth (pelvis pose and velocities,
// and the contact force its height term picks the stance foot by): the proof that the policy
// walks on what a robot can know. Exit status: 0 done (the robot did not fall), 1 usage or
// configuration error, 2 the robot fell or the filter reported unhealthy.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/estimation/contact_ekf.h"
#include "cassie_irl/gait/reference_start.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {

struct Accum {
  double sum2 = 0.0, max = 0.0;
  long n = 0;
  void add(double e) {
    sum2 += e * e;
    max = std::max(max, std::abs(e));
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum2 / n) : 0.0; }
};

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

Eigen::Quaterniond quat(const sim::Quat& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
Eigen::Vector3d vec(const sim::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Runs the shipped expert walking with the contact-aided invariant EKF fed at 2 kHz with the "
      "simulated IMU and encoders, and prints its errors against the simulator's ground truth.",
      "eval_estimator"};
  app.footer("Exit status: 0 done, 1 usage or configuration error, 2 the robot fell or the filter was unhealthy.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  double seconds = 60.0;
  std::string noise = "on", policy_path = "config/policies/expert_mlp.yaml", config_path = "config/estimator.yaml";
  std::string env_path = "config/imitation.yaml", trace_path, out_path;
  std::uint64_t seed = 1;
  bool closed_loop = false;
  app.add_option("--seconds", seconds, "simulated seconds of walking (> 0)")->capture_default_str();
  app.add_option("--noise", noise, "sensor noise of the simulator (sim config's noise: section)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the sensor noise")->capture_default_str();
  app.add_flag("--closed-loop", closed_loop, "the policy observes the estimate instead of the truth");
  app.add_option("--policy", policy_path, "imitation policy (cassie_irl_mlp_v1 with action_scale)")
      ->capture_default_str();
  app.add_option("--config", config_path, "estimator config")->capture_default_str();
  app.add_option("--env", env_path, "imitation env config (its sim config is used)")->capture_default_str();
  app.add_option("--trace", trace_path, "CSV of truth and estimate every 10 ticks (default: none)");
  app.add_option("--out", out_path, "YAML summary (default: none written)");
  if (const auto status = parseCommandLine(app, argc, argv, "eval_estimator")) return *status;
  try {
    if (!(seconds > 0.0)) throw ConfigError("--seconds must be > 0");
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(env_path));
    ec.sim.noise.enabled = noise == "on";
    ec.sim.noise.seed = seed;
    sim::CassieSim sim(ec.sim);
    const estimation::EstimatorConfig econf = estimation::loadEstimatorConfig(sim::resolvePath(config_path));
    estimation::ContactEkf ekf(econf);
    control::ImitationPolicyConfig pc;
    pc.policy_file = policy_path;
    pc.trajectory = ec.trajectory;
    control::ImitationPolicyController controller(pc);
    const gait::ReferenceTrajectory ref = gait::ReferenceTrajectory::load(sim::resolvePath(ec.trajectory));
    const gait::ReferenceSample& s0 = ref.samples[0];
    gait::placeOnReference(sim, s0);

    const double dt = sim.physicsTimestep();
    const long ticks = std::lround(seconds / dt);
    const sim::SensorSnapshot& truth = sim.sensors();
    ekf.reset(vec(truth.pelvis_position), quat(truth.pelvis_orientation), vec(truth.pelvis_linear_velocity));
    ekf.update(estimation::inputFromSnapshot(truth, 0.0));  // the first IMU reading; no time passes

    std::ofstream trace;
    if (!trace_path.empty()) {
      trace.open(trace_path);
      trace << "t,x,y,z,vx,vy,vz,ex,ey,ez,evx,evy,evz,tilt_deg,yaw_err_deg,fz_l,fz_r,fz_est_l,fz_est_r,c_l,c_r\n";
    }
    Accum tilt, yaw, vx, vy, vz, height;
    long agree = 0, samples = 0, unhealthy = 0;
    bool fell = false;
    std::uint64_t control_step = 0;
    const Eigen::Vector3d start = vec(truth.pelvis_position);
    double drift_10 = -1.0;
    long k = 0;
    for (; k < ticks; ++k) {
      if (k % ec.sim.control_steps == 0) {
        sim::SensorSnapshot state = truth;
        state.step = control_step++;  // the controller's phase clock counts control periods
        if (closed_loop) estimation::applyEstimate(ekf.estimate(), state);
        sim.setTargetSafe(controller.act(state));
      }
      if (sim.stepPhysics(1) != sim::StepStatus::kOk) {
        fell = true;
        break;
      }
      const estimation::Estimate& e = ekf.update(estimation::inputFromSnapshot(truth, dt));
      if (!e.healthy) ++unhealthy;
      const Eigen::Quaterniond qt = quat(truth.pelvis_orientation);
      const Eigen::Vector3d zt = qt.toRotationMatrix().transpose().col(2),
                            ze = e.orientation.toRotationMatrix().transpose().col(2);
      const double tilt_deg = std::acos(std::clamp(zt.dot(ze), -1.0, 1.0)) * 180.0 / M_PI;
      const double yaw_deg = std::remainder(yawOf(e.orientation) - yawOf(qt), 2.0 * M_PI) * 180.0 / M_PI;
      const Eigen::Vector3d ev = e.linear_velocity - vec(truth.pelvis_linear_velocity);
      const Eigen::Vector3d ep = e.position - vec(truth.pelvis_position);
      tilt.add(tilt_deg);
      yaw.add(yaw_deg);
      vx.add(ev.x());
      vy.add(ev.y());
      vz.add(ev.z());
      height.add(ep.z());
      for (std::size_t l = 0; l < 2; ++l) {
        agree += (truth.foot_wrench[l][2] > env::kStanceForce) == e.contact[l] ? 1 : 0;
        ++samples;
      }
      if (k + 1 == std::lround(10.0 / dt)) drift_10 = ep.head<2>().norm();
      if (trace.is_open() && k % 10 == 0) {
        trace << truth.time << "," << truth.pelvis_position[0] << "," << truth.pelvis_position[1] << ","
              << truth.pelvis_position[2] << "," << truth.pelvis_linear_velocity[0] << ","
              << truth.pelvis_linear_velocity[1] << "," << truth.pelvis_linear_velocity[2] << "," << ep.x() << ","
              << ep.y() << "," << ep.z() << "," << ev.x() << "," << ev.y() << "," << ev.z() << "," << tilt_deg << ","
              << yaw_deg << "," << truth.foot_wrench[0][2] << "," << truth.foot_wrench[1][2] << ","
              << e.contact_force[0] << "," << e.contact_force[1] << "," << e.contact[0] << "," << e.contact[1] << "\n";
      }
      if (truth.pelvis_position[2] < ec.min_height) {
        fell = true;
        break;
      }
    }
    const estimation::Estimate& e = ekf.estimate();
    const double walked = (vec(truth.pelvis_position) - start).head<2>().norm();
    const double drift = (e.position - vec(truth.pelvis_position)).head<2>().norm();
    const double agreement = samples ? 100.0 * agree / samples : 0.0;
    std::cout << std::fixed << std::setprecision(4);
    std::cout << "[eval_estimator] " << k * dt << " s of walking, noise " << noise << ", policy on "
              << (closed_loop ? "the estimate" : "the truth") << (fell ? ", FELL" : ", no fall") << "\n"
              << "  walked " << walked << " m\n"
              << "  tilt (roll/pitch) error: rms " << tilt.rms() << " deg, max " << tilt.max << " deg\n"
              << "  yaw error: rms " << yaw.rms() << " deg, max " << yaw.max << " deg\n"
              << "  velocity error rms x/y/z: " << vx.rms() << " " << vy.rms() << " " << vz.rms() << " m/s (max "
              << vx.max << " " << vy.max << " " << vz.max << ")\n"
              << "  height error: rms " << height.rms() << " m, max " << height.max << " m\n"
              << "  horizontal drift: " << drift << " m at the end (" << (walked > 0 ? 100.0 * drift / walked : 0.0)
              << " % of the distance)";
    if (drift_10 >= 0.0) std::cout << ", " << drift_10 << " m at 10 s";
    std::cout << "\n  contact agreement with the simulator's foot force (> " << env::kStanceForce
              << " N): " << agreement << " %\n"
              << "  unhealthy ticks: " << unhealthy << "\n";
    if (!out_path.empty()) {
      std::ofstream out(out_path);
      out << std::setprecision(6) << "seconds: " << k * dt << "\nnoise: " << noise
          << "\nclosed_loop: " << (closed_loop ? "true" : "false") << "\nfell: " << (fell ? "true" : "false")
          << "\nwalked_m: " << walked << "\ntilt_rms_deg: " << tilt.rms() << "\ntilt_max_deg: " << tilt.max
          << "\nyaw_rms_deg: " << yaw.rms() << "\nyaw_max_deg: " << yaw.max << "\nvelocity_rms_mps: [" << vx.rms()
          << ", " << vy.rms() << ", " << vz.rms() << "]\nheight_rms_m: " << height.rms()
          << "\nheight_max_m: " << height.max << "\ndrift_m: " << drift << "\ndrift_10s_m: " << drift_10
          << "\ncontact_agreement_pct: " << agreement << "\nunhealthy_ticks: " << unhealthy << "\n";
    }
    return fell || unhealthy > 0 ? 2 : 0;
  } catch (const std::exception& ex) {
    std::cerr << "[eval_estimator] error: " << ex.what() << "\n";
    return 1;
  }
}
