// The pelvis height above the ground under the stance foot, from leg kinematics and contact: the
// observation's height term in training, on the stream (graph, bags) and in the policy node.
//
// Forward kinematics of the measured joint angles and the IMU's orientation (the pelvis at the
// origin) give each foot's capsule; its lowest point is where it touches the ground. The height
// is minus that point's z for the stance foot: the one with the larger vertical contact force,
// or, when neither carries kStanceForce (flight), the lower foot. Everything it uses a Cassie
// measures (encoders, IMU, foot contact); nothing comes from the simulator's terrain or its
// pelvis position: on flat ground it equals the true height to 1 cm while a foot is down
// (test), on rough ground it is the height above the stance foot's ground.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::env {

// vertical contact force (N) from which a foot counts as the stance foot
constexpr double kStanceForce = 20.0;

class PelvisHeight {
 public:
  // a robot model with the project's joint and foot names (the bare robot or a scene); throws
  // ModelError naming the file and the missing object
  explicit PelvisHeight(const std::string& model_path = "urdf/cassie.xml");
  PelvisHeight(const PelvisHeight& other);
  PelvisHeight& operator=(const PelvisHeight& other);
  PelvisHeight(PelvisHeight&&) noexcept = default;
  PelvisHeight& operator=(PelvisHeight&&) noexcept = default;

  // the height (m); never throws (one mj_kinematics on the estimator's own data: not to be
  // shared between threads)
  double operator()(const sim::SensorSnapshot& s) const noexcept;
  // the lowest point's z of each foot relative to the pelvis origin, world-aligned (m), as of
  // the last call
  const std::array<double, 2>& lowestPoints() const { return lowest_; }

 private:
  std::shared_ptr<const mjModel> model_;
  model::MjDataPtr data_;
  model::CassieIndex index_;
  std::array<int, 2> foot_geom_{};
  mutable std::array<double, 2> lowest_{};
};

}  // namespace cassie_irl::env
