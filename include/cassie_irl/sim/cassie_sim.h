// CassieSim: Cassie in MuJoCo 2.2 with the 2 kHz joint PD loop and motor model, terrains, the
// gantry, and a sensor snapshot of what Cassie's sensors and state estimator report.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/motor_model.h"
#include "cassie_irl/sim/perturbation.h"
#include "cassie_irl/sim/sim_config.h"
#include "cassie_irl/sim/terrain.h"

namespace cassie_irl::sim {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w, x, y, z
using JointArray = std::array<double, model::kNumJoints>;

// one reading of the robot, taken at the end of a control period
struct SensorSnapshot {
  std::uint64_t step = 0;     // control steps since reset
  double time = 0.0;          // simulated seconds since reset
  JointArray q{};             // state joints (rad), order of kJointNames
  JointArray qd{};            // (rad/s)
  MotorArray motor_torque{};  // joint-side torque delivered by each motor (N m)
  // IMU at the pelvis (frame of the imu site, aligned with the pelvis)
  Quat imu_orientation{1, 0, 0, 0};
  Vec3 imu_gyro{};           // rad/s, IMU frame
  Vec3 imu_accelerometer{};  // m/s^2, IMU frame (specific force: +9.81 up at rest)
  // state estimate (ground truth here): pelvis origin in the world frame
  Vec3 pelvis_position{};
  Quat pelvis_orientation{1, 0, 0, 0};
  Vec3 pelvis_linear_velocity{};   // world frame
  Vec3 pelvis_angular_velocity{};  // pelvis frame
  // per foot [left, right]: contact wrench on the foot from the ground, world frame, force
  // (N) then torque (N m) about the foot point; the foot point's world position; touch (N)
  std::array<std::array<double, 6>, model::kNumLegs> foot_wrench{};
  std::array<Vec3, model::kNumLegs> foot_position{};
  std::array<double, model::kNumLegs> foot_touch{};
  // whole body
  Vec3 com_position{};
  Vec3 com_velocity{};
  Vec3 angular_momentum{};  // about the CoM, world frame
  bool on_gantry = false;
};

// result of stepping; never throws inside the loop
enum class StepStatus { kOk, kUnstable };

struct ResetOptions {
  std::optional<std::string> terrain;  // keep the current one when empty
  std::optional<std::uint64_t> terrain_seed;
  double x = 0.0, y = 0.0, yaw = 0.0;  // pelvis placement on the ground (m, m, rad)
  std::optional<bool> on_gantry;       // default: config.start_on_gantry
};

class CassieSim {
 public:
  // loads the model named by config.model_path; throws ModelError / ConfigError with the fix
  explicit CassieSim(const SimConfig& config);

  // back to the standing pose, springs at rest, loops closed, feet on the ground
  void reset(const ResetOptions& options = {});
  // places the robot in a given full configuration (qpos size nq, qvel size nv, MuJoCo layout),
  // off the gantry, motors idle, the given target held; the terrain height under the pelvis is
  // added to its z. Throws InvalidArgument on a size mismatch or a non-finite value.
  void resetToState(const std::vector<double>& qpos, const std::vector<double>& qvel, const MotorCommand& target);
  // regenerates the terrain (takes effect immediately; call reset() to re-place the robot)
  void setTerrain(const std::string& name, std::uint64_t seed);

  // the command held until the next call; throws InvalidArgument on non-finite values
  void setTarget(const MotorCommand& target);
  // the same, never throws: a non-finite target is replaced by the damping command and false
  // is returned
  bool setTargetSafe(const MotorCommand& target) noexcept;
  const MotorCommand& target() const { return target_; }
  // the standing posture's motor positions with the published gains
  MotorCommand standingTarget() const;

  // integrates one control period (config.control_steps physics steps) and takes the snapshot
  StepStatus stepControl();
  // integrates n physics steps under the PD/motor loop and takes the snapshot; with
  // read_sensors false the snapshot is left for refreshSensors() (the realtime loop steps one
  // physics step per 2 kHz tick and reads the sensors once per control period)
  StepStatus stepPhysics(int n, bool read_sensors = true);
  // takes the snapshot now if a stepPhysics(n, false) left it behind the state
  void refreshSensors() {
    if (sensors_stale_) takeSnapshot();
  }
  bool sensorsStale() const { return sensors_stale_; }

  // perturbs the robot and its sensing (sim/perturbation.h; the constructor applies the config's
  // `perturbation`): the model's masses, friction and springs and the drives change now, and hold
  // from the next reset() / resetToState() on (call one next: the change clears the motors' delay
  // line and the state); `seed` draws the sensing noise and the per-episode biases. The nominal
  // Perturbation{} restores the model as loaded, with bit-identical dynamics. Throws ConfigError
  // naming the parameter for a value out of its range.
  void setPerturbation(const Perturbation& p, std::uint64_t seed = 0);
  const Perturbation& perturbation() const { return perturbation_; }
  // the reading a controller receives: sensors() observation_delay ago (the reset state before
  // that much time has passed), with the perturbation's encoder, IMU and velocity noise and bias;
  // sensors() itself when the perturbation changes no sensing. Only the controller's view: rewards
  // and terminations judge sensors().
  const SensorSnapshot& observed() const { return perturbation_.changesSensing() ? observed_ : snapshot_; }
  // a force on the pelvis's centre of mass (world frame, N) for `duration` s of physics steps from
  // the next step on (a push: impulse = force x duration); reset() cancels it
  void push(const Vec3& force, double duration);
  bool pushing() const { return push_steps_left_ > 0; }

  void holdOnGantry();  // weld the pelvis where it is now
  void releaseGantry();
  bool onGantry() const;

  const SensorSnapshot& sensors() const { return snapshot_; }
  const SimConfig& config() const { return config_; }
  TerrainType terrain() const { return terrain_type_; }
  const Heightfield& heightfield() const { return heightfield_; }
  const std::string& lastError() const { return last_error_; }
  double physicsTimestep() const { return model_->opt.timestep; }
  std::uint64_t controlStep() const { return snapshot_.step; }

  // benchmarks: when on, the wall time spent inside mj_step is accumulated
  void setProfiling(bool on) { profiling_ = on; }
  double mjStepSeconds() const { return mj_step_seconds_; }

  // raw MuJoCo access (read-mostly; benchmarks, tests, viewers)
  const mjModel* model() const { return model_.get(); }
  // the MJCF file the model was loaded from (simModelFile: the adapted scene for a model_map)
  const std::string& modelFile() const { return model_file_; }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const model::CassieIndex& index() const { return index_; }

 private:
  void applyTerrain();
  void computeStandingQpos();
  void takeSnapshot();
  void readSensors(SensorSnapshot& s);
  void startObservations();
  void perturbObservation(SensorSnapshot& s);
  void applyModelPerturbation();
  bool stateFinite() const;

  SimConfig config_;
  std::string model_file_;
  model::MjModelPtr model_;
  model::MjDataPtr data_;
  model::CassieIndex index_;
  MotorModel motors_;
  MotorCommand target_;
  TerrainType terrain_type_ = TerrainType::kFlat;
  Heightfield heightfield_;
  std::vector<mjtNum> standing_qpos_;  // at the origin, feet on z = 0
  std::mt19937_64 noise_rng_;
  SensorSnapshot snapshot_;
  // perturbation: the model as loaded, the delayed readings (physics step, reading), the draws
  model::MjModelPtr nominal_;
  Perturbation perturbation_;
  int observation_delay_steps_ = 0;
  std::uint64_t physics_steps_ = 0;  // since the last reset
  std::deque<std::pair<std::uint64_t, SensorSnapshot>> pending_;
  SensorSnapshot observed_;
  std::mt19937_64 sensing_rng_;
  JointArray encoder_offset_{};
  Vec3 tilt_axis_{1, 0, 0}, velocity_offset_{};
  int push_steps_left_ = 0;
  bool mass_changed_ = false;
  bool sensors_stale_ = false;
  std::string last_error_;
  std::array<double, model::kNumMotors> q_motor_{}, qd_motor_{}, ctrl_{};
  bool profiling_ = false;
  double mj_step_seconds_ = 0.0;
};

}  // namespace cassie_irl::sim
