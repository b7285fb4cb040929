// CassieState in (ros/conversions.h readStateMsg), from a driver, the bridge or a bag: random field
// values and array sizes. An accepted state must be finite, and the controllers the policy node
// runs on it (standing, and the imitation policy on the shipped expert) must answer without a
// crash; the derived standard messages (joint_states, imu, odometry, tf, markers) are built from it.
#include <cmath>

#include "cassie_irl/control/controller_factory.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/sim/sim_config.h"
#include "ros_fill.h"

using namespace cassie_irl;

namespace {
template <class A>
bool allFinite(const A& a) {
  for (double v : a) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

bool finite(const sim::SensorSnapshot& s) {
  bool ok = std::isfinite(s.time) && allFinite(s.q) && allFinite(s.qd) && allFinite(s.motor_torque) &&
            allFinite(s.foot_touch) && allFinite(s.imu_orientation) && allFinite(s.imu_gyro) &&
            allFinite(s.imu_accelerometer) && allFinite(s.pelvis_position) && allFinite(s.pelvis_orientation) &&
            allFinite(s.pelvis_linear_velocity) && allFinite(s.pelvis_angular_velocity) && allFinite(s.com_position) &&
            allFinite(s.com_velocity) && allFinite(s.angular_momentum);
  for (const auto& l : s.foot_wrench) ok = ok && allFinite(l);
  for (const auto& l : s.foot_position) ok = ok && allFinite(l);
  return ok;
}

std::vector<std::unique_ptr<control::Controller>> makeControllers() {
  std::vector<std::unique_ptr<control::Controller>> out;
  control::ControllerSpec spec;
  spec.standing = sim::loadSimConfig(sim::resolvePackagePath("config/sim.yaml")).standing;
  out.push_back(control::makeController(spec));
  spec.mode = "imitation";
  spec.policy_file = sim::resolvePackagePath("config/policies/expert_mlp.yaml");
  out.push_back(control::makeController(spec));
  return out;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto controllers = makeControllers();
  FuzzedDataProvider in(data, size);
  // half the inputs mostly ordinary, so that a few bad fields get past the checks of the others
  fuzz::awkwardOdds() = in.ConsumeBool() ? 4 : 1024;
  CassieState msg;
  fuzz::fillState(in, msg);
  sim::SensorSnapshot s;
  std::string error;
  fuzz::expectDocumentedErrors("state_msg", [&] {
    if (!graph::readStateMsg(msg, s, &error)) {
      if (error.empty()) fuzz::finding("state_msg", "refused without a reason");
      return;
    }
    if (!finite(s)) fuzz::finding("state_msg", "a non-finite state accepted");
    for (const auto& c : controllers) {
      if (msg.step == 0) c->reset();
      (void)c->act(s);
    }
    sensor_msgs::JointState js;
    graph::createJointStateMsg(msg, js);
    sensor_msgs::Imu imu;
    graph::createImuMsg(msg, imu);
    nav_msgs::Odometry odom;
    graph::createOdometryMsg(msg, odom);
    geometry_msgs::TransformStamped tf;
    graph::createPelvisTransform(msg, tf);
    visualization_msgs::Marker marker;
    graph::createComMarker(msg, marker);
    for (std::size_t l = 0; l < model::kNumLegs; ++l) {
      geometry_msgs::WrenchStamped w;
      graph::createFootWrenchMsg(msg, l, w);
      graph::createFootContactTransform(msg, l, tf);
    }
  });
  return 0;
}
