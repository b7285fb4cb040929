// Cost of the contact-aided invariant EKF per 2 kHz tick, on one core: a recorded input stream of
// the expert walking (IMU and encoders of CassieSim with sensor noise on, 2 s, every stance
// pattern: single and double support, touch-down and lift-off) is replayed through
//   - update(): leg kinematics of both legs + contact detection + propagation + correction
//   - propagate() alone (the 21-state covariance step)
// Each tick is timed on its own (steady_clock); median and p99 over all ticks of all repetitions.
//
//   bench_estimator [--repeat N]
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <vector>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/estimation/contact_ekf.h"
#include "cassie_irl/gait/reference_start.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
  double median = 0.0, p99 = 0.0, max = 0.0;
};

Stats stats(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  Stats s;
  if (us.empty()) return s;
  s.median = us[us.size() / 2];
  s.p99 = us[std::min(us.size() - 1, static_cast<std::size_t>(0.99 * us.size()))];
  s.max = us.back();
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cost of the contact-aided invariant EKF per 2 kHz tick (update, and propagation alone).",
               "bench_estimator"};
  int repeat = 5;
  app.add_option("--repeat", repeat, "replays of the 2 s recording")->capture_default_str();
  if (const auto status = parseCommandLine(app, argc, argv, "bench_estimator")) return *status;
  try {
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
    ec.sim.noise.enabled = true;
    sim::CassieSim sim(ec.sim);
    control::ImitationPolicyConfig pc;
    pc.policy_file = "config/policies/expert_mlp.yaml";
    control::ImitationPolicyController controller(pc);
    const gait::ReferenceTrajectory ref = gait::ReferenceTrajectory::load(sim::resolvePath(ec.trajectory));
    const gait::ReferenceSample& s0 = ref.samples[0];
    gait::placeOnReference(sim, s0);
    const double dt = sim.physicsTimestep();
    std::vector<estimation::EstimatorInput> inputs;
    const sim::SensorSnapshot& s = sim.sensors();
    const sim::SensorSnapshot initial = s;
    std::uint64_t control_step = 0;
    for (int k = 0; k < 4000; ++k) {
      if (k % ec.sim.control_steps == 0) {
        sim::SensorSnapshot state = s;
        state.step = control_step++;
        sim.setTargetSafe(controller.act(state));
      }
      sim.stepPhysics(1);
      inputs.push_back(estimation::inputFromSnapshot(s, dt));
    }

    estimation::ContactEkf ekf(estimation::loadEstimatorConfig(sim::resolvePath("config/estimator.yaml")));
    std::vector<double> update_us, propagate_us;
    long stance_ticks[3] = {0, 0, 0};
    for (int r = 0; r < repeat; ++r) {
      ekf.reset(Eigen::Vector3d(initial.pelvis_position.data()),
                Eigen::Quaterniond(initial.pelvis_orientation[0], initial.pelvis_orientation[1],
                                   initial.pelvis_orientation[2], initial.pelvis_orientation[3]),
                Eigen::Vector3d(initial.pelvis_linear_velocity.data()));
      for (const auto& in : inputs) {
        const auto t0 = Clock::now();
        const estimation::Estimate& e = ekf.update(in);
        const auto t1 = Clock::now();
        ekf.propagate(0.0);  // keeps the clock honest: the call itself, no time passes
        const auto t2 = Clock::now();
        ekf.propagate(1e-9);  // the full covariance step with a negligible dt
        const auto t3 = Clock::now();
        update_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        propagate_us.push_back(std::chrono::duration<double, std::micro>((t3 - t2)).count());
        ++stance_ticks[(e.contact[0] ? 1 : 0) + (e.contact[1] ? 1 : 0)];
      }
    }
    const Stats u = stats(update_us), p = stats(propagate_us);
    std::cout << std::fixed << std::setprecision(2) << "[bench_estimator] " << update_us.size()
              << " ticks (feet in contact: 0 " << stance_ticks[0] << ", 1 " << stance_ticks[1] << ", 2 "
              << stance_ticks[2] << ")\n"
              << "  update (kinematics + contacts + propagation + correction): median " << u.median << " us, p99 "
              << u.p99 << " us, max " << u.max << " us\n"
              << "  propagation alone: median " << p.median << " us, p99 " << p.p99 << " us\n"
              << "  budget at 2 kHz: 500 us per tick; update uses " << 100.0 * u.median / 500.0 << " % (median)\n";
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "[bench_estimator] error: " << ex.what() << "\n";
    return 1;
  }
}
