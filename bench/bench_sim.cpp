// Physics throughput of the project's Cassie model, on one core, in one run:
//   - bare mj_step with a plain PD written to ctrl, on flat ground and on every terrain
//   - the same loop on MuJoCo Menagerie's Cassie (path given as an argument), for the ratio
//   - CassieSim's full loop (PD + motor model every step, snapshot every control period) over
//     bare mj_step on the same model: the overhead
//   - sim_bridge's realtime tick (hw::SimRobot::write, one physics step) reading the sensors at
//     every tick against once per control period (issue 19, structure item 5), alternating rounds
// Each episode starts at the standing pose and runs 0.5 s of simulated time before a reset, so
// both models see the same mix of standing and folding contacts.
//
//   bench_sim [--menagerie PATH/scene.xml] [--seconds S] [--out FILE.yaml]
#include <algorithm>
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "bench_record.h"
#include "cassie_irl/hw/sim_robot.h"
#include "cassie_irl/model/cassie_layout.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kEpisodeSeconds = 0.5;

struct PdLoop {
  std::vector<int> qadr, dadr, act;
  std::vector<double> target, kp, kd, gear, limit;
};

// a plain PD on the motors, the same code for both models
void applyPd(const mjModel* m, mjData* d, const PdLoop& pd) {
  for (std::size_t k = 0; k < pd.act.size(); ++k) {
    const double tau = pd.kp[k] * (pd.target[k] - d->qpos[pd.qadr[k]]) - pd.kd[k] * d->qvel[pd.dadr[k]];
    d->ctrl[pd.act[k]] = std::clamp(tau / pd.gear[k], -pd.limit[k], pd.limit[k]);
  }
}

PdLoop makePd(const mjModel* m, const mjData* d_stand, const std::vector<std::string>& joints) {
  PdLoop pd;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const int j = model::requireId(m, mjOBJ_JOINT, joints[k]);
    int a = -1;
    for (int i = 0; i < m->nu; ++i) {
      if (m->actuator_trnid[2 * i] == j) a = i;
    }
    if (a < 0) throw std::runtime_error("no actuator drives " + joints[k]);
    pd.qadr.push_back(m->jnt_qposadr[j]);
    pd.dadr.push_back(m->jnt_dofadr[j]);
    pd.act.push_back(a);
    pd.target.push_back(d_stand->qpos[m->jnt_qposadr[j]]);
    pd.kp.push_back(model::motorSpec(k).kp);
    pd.kd.push_back(model::motorSpec(k).kd);
    pd.gear.push_back(model::motorSpec(k).gear);
    pd.limit.push_back(model::motorSpec(k).motor_torque_limit);
  }
  return pd;
}

// steps/s of bare mj_step + plain PD, resetting to qpos_stand every episode
double bareRate(const mjModel* m, const std::vector<double>& qpos_stand, const PdLoop& pd, double seconds) {
  model::MjDataPtr d = model::makeData(m);
  const int per_episode = static_cast<int>(kEpisodeSeconds / m->opt.timestep);
  long steps = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    mj_resetData(m, d.get());
    std::copy(qpos_stand.begin(), qpos_stand.end(), d->qpos);
    for (int i = 0; i < per_episode; ++i) {
      applyPd(m, d.get(), pd);
      mj_step(m, d.get());
    }
    steps += per_episode;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return steps / elapsed;
}

// steps/s of CassieSim's own loop (PD + motor model per step, snapshot per control period)
double cassieSimRate(sim::CassieSim& s, double seconds) {
  const int periods = static_cast<int>(kEpisodeSeconds / (s.config().control_steps * s.physicsTimestep()));
  long steps = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    sim::ResetOptions r;
    r.on_gantry = false;
    s.reset(r);
    for (int i = 0; i < periods; ++i) s.stepControl();
    steps += static_cast<long>(periods) * s.config().control_steps;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return steps / elapsed;
}

// microseconds per realtime tick: one physics step, the sensors read at every tick or once per period
double tickMicros(sim::CassieSim& s, bool every_tick, double seconds) {
  hw::SimRobot robot(s, 2000.0);
  const int period = s.config().control_steps;
  long ticks = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    sim::ResetOptions r;
    r.on_gantry = false;
    s.reset(r);
    for (int i = 0; i < 1000; ++i) {
      if (every_tick)
        s.stepPhysics(1);
      else
        robot.write();
      if ((i + 1) % period == 0) (void)robot.sensors();
    }
    ticks += 1000;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return 1e6 * elapsed / ticks;
}

std::vector<std::string> motorJoints(const char* sep) {
  std::vector<std::string> out;
  for (auto name : model::kMotorNames) {
    std::string s(name);
    std::replace(s.begin(), s.end(), '_', sep[0]);
    out.push_back(s);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bench::Record record("bench_sim", argc, argv);
  std::string menagerie;
  double seconds = 3.0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--menagerie") && i + 1 < argc)
      menagerie = argv[++i];
    else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc)
      seconds = std::stod(argv[++i]);
    else {
      std::cerr << "usage: bench_sim [--menagerie PATH/scene.xml] [--seconds S] [--out FILE.yaml]\n";
      return 1;
    }
  }
  std::cout << "bench_sim: physics steps/s on one core (dt 0.5 ms), " << seconds << " s per figure, episodes of "
            << kEpisodeSeconds << " s from standing\n";
  std::cout << std::fixed << std::setprecision(0);

  sim::SimConfig cfg = sim::loadSimConfig(sim::resolvePath("config/sim.yaml"));
  for (const char* terrain : sim::kTerrainNames) {
    cfg.terrain = terrain;
    cfg.start_on_gantry = false;
    sim::CassieSim s(cfg);
    std::vector<double> stand(s.data()->qpos, s.data()->qpos + s.model()->nq);
    PdLoop pd = makePd(s.model(), s.data(), motorJoints("_"));
    const double bare = bareRate(s.model(), stand, pd, seconds);
    const double full = cassieSimRate(s, seconds);
    std::cout << "  cassie_irl " << std::setw(8) << terrain << ": bare mj_step+PD " << std::setw(7) << bare
              << "   CassieSim loop " << std::setw(7) << full << "   overhead " << std::setprecision(1)
              << 100.0 * (bare / full - 1.0) << "%\n"
              << std::setprecision(0);
    record.figure(std::string(terrain) + "_bare_steps_per_s", bare, "physics steps/s, one core");
    record.figure(std::string(terrain) + "_cassiesim_steps_per_s", full, "physics steps/s, one core");
  }
  {
    cfg.terrain = "flat";
    sim::CassieSim s(cfg);
    std::vector<double> every, once;
    for (int r = 0; r < 5; ++r) {
      every.push_back(tickMicros(s, true, seconds / 10));
      once.push_back(tickMicros(s, false, seconds / 10));
    }
    std::sort(every.begin(), every.end());
    std::sort(once.begin(), once.end());
    std::cout << std::setprecision(1) << "  realtime tick (flat, median of 5 alternating rounds): sensors every tick "
              << every[2] << " us, once per period " << once[2] << " us: " << std::setprecision(2) << every[2] / once[2]
              << "x\n"
              << std::setprecision(0);
    record.figure("tick_sensors_every_tick_us", every[2], "us");
    record.figure("tick_sensors_once_per_period_us", once[2], "us");
  }
  if (!menagerie.empty()) {
    model::LoadedModel ref = model::loadMjcf(menagerie);
    model::MjDataPtr d = model::makeData(ref.model.get());
    if (ref.model->nkey > 0) mj_resetDataKeyframe(ref.model.get(), d.get(), 0);
    std::vector<double> stand(d->qpos, d->qpos + ref.model->nq);
    PdLoop pd = makePd(ref.model.get(), d.get(), motorJoints("-"));
    // the two models alternately, several rounds, so machine load hits both alike
    cfg.terrain = "flat";
    sim::CassieSim ours(cfg);
    std::vector<double> our_stand(ours.data()->qpos, ours.data()->qpos + ours.model()->nq);
    PdLoop our_pd = makePd(ours.model(), ours.data(), motorJoints("_"));
    std::vector<double> ratios, ref_rates, our_rates;
    const int rounds = 7;
    for (int r = 0; r < rounds; ++r) {
      our_rates.push_back(bareRate(ours.model(), our_stand, our_pd, seconds / rounds));
      ref_rates.push_back(bareRate(ref.model.get(), stand, pd, seconds / rounds));
      ratios.push_back(our_rates.back() / ref_rates.back());
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    std::cout << "  menagerie      flat: bare mj_step+PD " << std::setw(7) << median(ref_rates)
              << "   (cassie_irl flat in the same rounds: " << median(our_rates) << ")\n"
              << "  ratio cassie_irl / menagerie (flat, bare), median of " << rounds
              << " alternating rounds: " << std::setprecision(2) << median(ratios) << "  [min "
              << *std::min_element(ratios.begin(), ratios.end()) << ", max "
              << *std::max_element(ratios.begin(), ratios.end()) << "]\n";
    record.figure("menagerie_flat_bare_steps_per_s", median(ref_rates), "physics steps/s, one core");
    record.figure("ratio_cassie_irl_over_menagerie", median(ratios), "x (median of alternating rounds)");
  } else {
    std::cout << "  (pass --menagerie PATH/scene.xml for the reference model's figure)\n";
  }
  record.figure("seconds_per_figure", seconds, "s");
  return record.write() ? 0 : 1;
}
