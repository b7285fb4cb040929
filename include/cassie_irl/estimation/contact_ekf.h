// Contact-aided invariant EKF for Cassie's floating base (Hartley, Ghaffari, Eustice, Grizzle:
// "Contact-aided invariant extended Kalman filtering for robot state estimation", IJRR 2020),
// written from the paper's equations for the project's sensors.
//
// State: X in SE_{2+K}(3) = (R, v, p, d_left, d_right) of the IMU (site "imu", aligned with the
// pelvis) in the world, with the world position d of each foot point in contact, plus gyro and
// accelerometer biases (the "imperfect" IEKF: the biases sit outside the group). The error is
// right-invariant, X = exp(xi) X_hat, so its dynamics do not depend on the estimate but through the
// bias terms (log-linear), and the leg-kinematics measurement y = R^T (d - p) has the constant
// Jacobian H = [0, 0, -I, I] at the foot's block.
//  - propagation at every tick with the IMU reading of the previous tick (zero-order hold; that is
//    also how MuJoCo's Euler step uses the acceleration it reports);
//  - a foot entering contact is augmented at p + R fk(q) (its error that of p plus the kinematic
//    noise), a foot leaving it is marginalised (its rows and columns dropped);
//  - correction with both stance feet at once.
// Contact comes from the spring deflections (ContactDetector); the outputs are the pelvis origin's
// pose, world-frame linear velocity and pelvis-frame angular velocity.
//
// Per tick nothing is allocated and nothing throws. A tick with a non-finite IMU reading
// propagates with the last good reading, a tick with non-finite joint angles skips the
// correction; both mark the estimate (input_valid false, rejected_inputs counted). If the filter
// itself produced a non-finite value, it returns to the last good state and reports unhealthy
// until a valid tick restores it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "cassie_irl/estimation/contact_detector.h"
#include "cassie_irl/estimation/leg_kinematics.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::estimation {

// noise densities are continuous-time (per sqrt(Hz)): the filter is right at any tick rate
struct EstimatorConfig {
  std::string model_path = "urdf/cassie.xml";  // package-relative; the leg kinematics' model
  double gravity = 9.81;                       // m/s^2
  double gyro_noise = 2e-3;                    // rad/s/sqrt(Hz)
  double accel_noise = 5e-2;                   // m/s^2/sqrt(Hz)
  bool estimate_biases = true;
  // slow bias walks: at 1e-4 / 1e-3 the biases absorbed the kinematic model error and yaw drifted
  // 6.7 deg in 60 s of walking (measured); at these it drifted 0.14 deg
  double gyro_bias_walk = 1e-5;    // rad/s^2/sqrt(Hz)
  double accel_bias_walk = 1e-4;   // m/s^3/sqrt(Hz)
  double foot_slip = 0.05;         // m/s/sqrt(Hz): random walk of a stance foot (slip, rolling)
  double kinematics_noise = 0.01;  // m: standard deviation of a foot measurement (model error)
  double encoder_noise = 2e-4;     // rad: encoder noise, mapped through the leg Jacobian
  // initial standard deviations
  double initial_orientation = 0.02;  // rad
  double initial_velocity = 1.0;      // m/s (large: a robot may start moving)
  double initial_position = 0.01;     // m
  double initial_gyro_bias = 0.001;   // rad/s
  double initial_accel_bias = 0.02;   // m/s^2
  double max_dt = 0.02;               // s: a longer tick is propagated as max_dt (a stall must not blow it up)
  ContactConfig contact;
};

// reads config/estimator.yaml-style files; every key optional (defaults above). Throws ConfigError
// naming the file and key on a missing file, bad YAML, an unknown key (with the one it probably
// meant) or a value of the wrong type or out of its range (naming the range).
EstimatorConfig loadEstimatorConfig(const std::string& path, std::ostream* log = nullptr);

// what the robot measures in one tick
struct EstimatorInput {
  double dt = 0.0005;                                       // s since the previous tick
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();           // rad/s, IMU frame
  Eigen::Vector3d accelerometer = Eigen::Vector3d::Zero();  // m/s^2, IMU frame (specific force)
  sim::JointArray q{};                                      // the 14 state joints (rad)
  sim::JointArray qd{};                                     // (rad/s); not used by the filter now
  // the IMU's own orientation estimate (a VectorNav reports one): used only to initialise
  bool has_orientation = false;
  Eigen::Quaterniond imu_orientation = Eigen::Quaterniond::Identity();
};

// the input of one simulator snapshot (its IMU and encoders, nothing of the ground truth)
EstimatorInput inputFromSnapshot(const sim::SensorSnapshot& s, double dt) noexcept;

struct Estimate {
  double time = 0.0;  // s of accumulated dt since reset
  // the pelvis origin
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world (m)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   // world (m/s)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // pelvis frame (rad/s)
  // per foot [left, right]
  std::array<bool, 2> contact{};
  std::array<double, 2> contact_force{};  // vertical force estimate (N)
  std::array<Eigen::Vector3d, 2> foot_position{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // world
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  bool initialized = false;
  bool healthy = true;                // state and covariance finite, covariance diagonal positive
  bool input_valid = true;            // this tick's input was finite
  std::uint64_t rejected_inputs = 0;  // ticks with a non-finite input since reset
};

class ContactEkf {
 public:
  static constexpr int kDim = 21;  // error: phi, v, p, d_left, d_right, gyro bias, accel bias
  using Covariance = Eigen::Matrix<double, kDim, kDim>;

  // throws ModelError / ConfigError (model, config values) with the fix
  explicit ContactEkf(const EstimatorConfig& config = {});

  // starts from a known pelvis state (the simulator's truth, or a calibrated start); the feet
  // enter as contact is detected. Biases zero, covariance the configured initial one but for the
  // velocity, known to velocity_std (m/s); initial_velocity is the uncertainty of a start the
  // filter takes itself (clear(): at rest, while the robot may be moving)
  void reset(const Eigen::Vector3d& pelvis_position, const Eigen::Quaterniond& pelvis_orientation,
             const Eigen::Vector3d& pelvis_velocity = Eigen::Vector3d::Zero(), double velocity_std = 0.1) noexcept;
  // forgets everything: the next update initialises from the input (orientation from
  // imu_orientation, or roll and pitch from the accelerometer; at rest; the pelvis at the height
  // the legs give, horizontal position 0)
  void clear() noexcept;

  // one tick: propagate to now with the previous IMU reading, then correct with the stance feet
  const Estimate& update(const EstimatorInput& in) noexcept;

  const Estimate& estimate() const { return est_; }
  bool healthy() const { return est_.healthy; }
  const Covariance& covariance() const { return P_; }
  const EstimatorConfig& config() const { return config_; }
  const LegKinematics& kinematics() const { return kin_; }
  const ContactDetector& contacts() const { return detector_; }

  // the two halves of update(), public for the benchmark; use update()
  void propagate(double dt) noexcept;
  void correct(const EstimatorInput& in) noexcept;

 private:
  struct State {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), p = Eigen::Vector3d::Zero();
    std::array<Eigen::Vector3d, 2> d{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    Eigen::Vector3d bg = Eigen::Vector3d::Zero(), ba = Eigen::Vector3d::Zero();
    std::array<bool, 2> active{};
  };

  void initializeFrom(const EstimatorInput& in) noexcept;
  void resetCovariance() noexcept;
  void updateContacts(const EstimatorInput& in) noexcept;
  void augment(std::size_t leg) noexcept;
  void marginalize(std::size_t leg) noexcept;
  bool finite() const noexcept;
  void writeEstimate() noexcept;

  EstimatorConfig config_;
  LegKinematics kin_;
  ContactDetector detector_;
  State x_, good_x_;
  Covariance P_, good_P_;
  Eigen::Vector3d gyro_prev_ = Eigen::Vector3d::Zero(), accel_prev_ = Eigen::Vector3d::Zero();
  bool have_imu_ = false;
  bool kin_valid_ = false;
  Eigen::Vector3d imu_in_pelvis_;
  Estimate est_;
};

// writes the estimate into a snapshot, where a hardware driver's state comes from: the pelvis
// pose, world linear velocity, pelvis-frame angular velocity, foot positions and the vertical
// contact force foot_wrench[l][2] (the other wrench entries zeroed: not estimated), so the
// observation and env::PelvisHeight's stance choice read what the robot can know
void applyEstimate(const Estimate& e, sim::SensorSnapshot& s) noexcept;

}  // namespace cassie_irl::estimation
