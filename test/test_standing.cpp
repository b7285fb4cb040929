// The balancing standing controller: released from the gantry it stays up for 30 s on every
// terrain's spawn area and recovers from lateral and forward pushes of 3 N s.
#include <gtest/gtest.h>

#include <cmath>

#include "cassie_irl/control/standing_controller.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;

namespace {

struct Outcome {
  double min_z = 1e9, max_z = -1e9;
  double final_com_offset = 0.0;  // horizontal CoM distance from the feet centre at the end (m)
  bool ok = true;
};

// runs the controller on a freshly reset sim; push (N) applied along `dir` from t0 for 0.2 s
Outcome run(const std::string& terrain, double seconds, const Eigen::Vector3d& push, double push_at) {
  sim::SimConfig c = sim::loadSimConfig("config/sim.yaml");
  c.terrain = terrain;
  c.terrain_seed = 2;
  sim::CassieSim s(c);
  control::StandingController ctl;
  s.releaseGantry();
  const double z0 = s.sensors().pelvis_position[2];
  Outcome out;
  const int periods = static_cast<int>(seconds / 0.03);
  for (int i = 0; i < periods; ++i) {
    const double t = s.sensors().time;
    mjtNum* f = s.data()->xfrc_applied + 6 * s.index().pelvis_body;
    for (int a = 0; a < 3; ++a) f[a] = (t >= push_at && t < push_at + 0.2) ? push[a] : 0.0;
    s.setTarget(ctl.act(s.sensors()));
    if (s.stepControl() != sim::StepStatus::kOk) {
      out.ok = false;
      break;
    }
    const double z = s.sensors().pelvis_position[2] - z0;
    if (i > 33) {  // after the first second of settling
      out.min_z = std::min(out.min_z, z);
      out.max_z = std::max(out.max_z, z);
    }
  }
  const auto& sn = s.sensors();
  const double cx = 0.5 * (sn.foot_position[0][0] + sn.foot_position[1][0]);
  const double cy = 0.5 * (sn.foot_position[0][1] + sn.foot_position[1][1]);
  out.final_com_offset = std::hypot(sn.com_position[0] - cx, sn.com_position[1] - cy);
  out.ok = out.ok && !model::hasWarnings(s.data());
  return out;
}

}  // namespace

TEST(StandingController, FeedForwardCarriesTheKnees) {
  control::StandingController ctl;
  // the knees carry most of the weight through the closed loops: tens of N m each, same sign
  EXPECT_GT(std::abs(ctl.feedForward()[3]), 20.0);
  EXPECT_NEAR(ctl.feedForward()[3], ctl.feedForward()[8], 1.0);
}

TEST(StandingController, StaysUpForThirtySecondsOnEveryTerrain) {
  for (const char* terrain : sim::kTerrainNames) {
    const Outcome o = run(terrain, 30.0, Eigen::Vector3d::Zero(), 1e9);
    std::cout << "[ stand ] " << terrain << ": pelvis height within [" << o.min_z << ", " << o.max_z
              << "] m of the start over 30 s\n";
    EXPECT_TRUE(o.ok) << terrain;
    EXPECT_GT(o.min_z, -0.05) << terrain;
    EXPECT_LT(o.max_z, 0.05) << terrain;
  }
}

TEST(StandingController, RecoversFromLateralAndForwardPushes) {
  // 15 N for 0.2 s = 3 N s, at the pelvis, in each horizontal direction
  for (const Eigen::Vector3d& push :
       {Eigen::Vector3d(0, 15, 0), Eigen::Vector3d(0, -15, 0), Eigen::Vector3d(15, 0, 0), Eigen::Vector3d(-15, 0, 0)}) {
    const Outcome o = run("flat", 8.0, push, 3.0);
    std::cout << "[ push ] (" << push.transpose() << ") N for 0.2 s: pelvis within [" << o.min_z << ", " << o.max_z
              << "] m, CoM " << o.final_com_offset << " m from the feet centre at the end\n";
    EXPECT_TRUE(o.ok);
    EXPECT_GT(o.min_z, -0.05);
    EXPECT_LT(o.max_z, 0.05);
    EXPECT_LT(o.final_com_offset, 0.05);
  }
}
