// A balancing standing controller for Cassie (ROS-free; the policy node's built-in `stand` mode).
//
// Every control period it
//   1. measures the pelvis height above the feet, the pelvis roll/pitch, and the CoM position and
//      velocity relative to the centre of the feet (only what the robot state reports);
//   2. commands a pelvis pose relative to the feet: the nominal standing pose corrected by PID
//      feedback on height, PD on roll/pitch, and PID on the CoM offset (shifting the pelvis to
//      bring the CoM back over the feet);
//   3. turns that pose into motor targets with the full-body IK (loops closed, soles level);
//   4. drives the foot motors against the sagittal CoM error (an ankle strategy: Cassie's line
//      feet can move the centre of pressure from heel to toe, the PD alone is far too soft);
//   5. drives the hip rolls against the lateral CoM error the same way (a hip strategy);
//   6. lengthens the leg on the lower side of a rolled pelvis through a knee torque;
//   7. adds feed-forward torques from the inverse statics of the standing pose (weight shared by
//      both feet, closed loops included), which fixed-target PD lacks and why it folds.
#pragma once

#include <memory>
#include <string>

#include "cassie_irl/control/controller.h"
#include "cassie_irl/gait/cassie_ik.h"

namespace cassie_irl::control {

struct StandingControllerConfig {
  std::string model_path = "urdf/cassie.xml";
  double pelvis_height = 0.98;  // pelvis origin above the feet's ground contact (m)
  double control_dt = 0.03;     // s between calls to act()
  // height: pelvis command offset = kp e + ki int(e) - kd z-dot
  double height_kp = 1.0, height_ki = 2.0, height_kd = 0.05;
  // roll/pitch: commanded tilt = -(kp angle + kd rate)
  double tilt_kp = 0.3, tilt_kd = 0.03;
  // CoM over the feet: pelvis shift = kp e + ki int(e) - kd com-dot (e: feet centre - CoM)
  // (separate lateral gains: the frontal plane is a parallelogram that only the hip rolls stiffen,
  // and the published hip-roll gains alone are softer than gravity's pull on it)
  double com_kp = 1.0, com_ki = 1.0, com_kd = 0.2;
  double lateral_kp = 30.0, lateral_ki = 1.0, lateral_kd = 3.0;
  // ankle (foot motor) torque per foot against the sagittal CoM offset, moving the centre of
  // pressure under the CoM: tau = -(kp e_x + kd x-dot) with e_x = CoM x - feet centre x
  double ankle_kp = 200.0, ankle_kd = 40.0;  // N m / m, N m s / m
  // hip-roll torque per leg against the lateral CoM offset (a hip strategy; the published
  // hip-roll PD is softer than gravity's pull on the frontal parallelogram of the two legs):
  // tau = hip_kp e_y + hip_kd y-dot, e_y = CoM y - feet centre y (heading frame)
  double hip_kp = 600.0, hip_kd = 100.0;  // N m / m, N m s / m
  // knee torque against pelvis roll: the lower side's leg is lengthened, the other shortened
  // (the legs' springs and soft knees let the pelvis roll under a lateral load)
  double roll_knee_kp = 300.0, roll_knee_kd = 30.0;  // N m / rad, N m s / rad
  double com_x_offset = 0.0;                         // desired CoM x relative to the feet centre (m)
  double max_shift = 0.12;                           // bound on the pelvis correction (m)
  double integral_limit = 0.1;
  double gain_scale = 1.0;  // multiplies the published PD gains
};

class StandingController : public Controller {
 public:
  explicit StandingController(const StandingControllerConfig& config = {});
  ~StandingController() override;

  void reset() override;
  sim::MotorCommand act(const sim::SensorSnapshot& state) noexcept override;
  std::string name() const override { return "stand"; }

  // the feed-forward motor torques of the standing pose (joint side, N m)
  const sim::MotorArray& feedForward() const { return tau_ff_; }
  // the motor positions of the nominal standing pose from the IK
  const sim::MotorArray& nominalTargets() const { return q_nominal_; }

 private:
  sim::MotorCommand compute(const sim::SensorSnapshot& s);

  StandingControllerConfig config_;
  std::unique_ptr<gait::CassieIk> ik_;
  Eigen::VectorXd qpos_;  // IK warm start
  sim::MotorArray tau_ff_{}, q_nominal_{};
  double height_integral_ = 0.0;
  Eigen::Vector2d com_integral_ = Eigen::Vector2d::Zero();
};

}  // namespace cassie_irl::control
