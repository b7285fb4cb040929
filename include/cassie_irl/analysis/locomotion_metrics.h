// Locomotion metrics of the adaptation stage, from a trace of one episode (one sample per control
// step, the state at the end of the step), and their combination over seeds.
//
// Definitions (the README quotes them):
//   mean sagittal speed  sum over the episode's steps of the CoM x-velocity, divided by the
//                        episode's nominal length (600): a fallen robot contributes 0 for the
//                        steps it did not walk (the authors' definition)
//   speed while walking  the same sum divided by the steps actually walked
//   travel               CoM x at the last step minus CoM x at the reset (m)
//   lateral drift        |CoM y - CoM y at reset| at the last step (final) and its largest value
//   lateral velocity std standard deviation of the CoM y-velocity over the steps walked
//   flight fraction      fraction of the steps walked with both feet's vertical ground force
//                        below the threshold (both feet off the ground)
#pragma once

#include <string>
#include <vector>

namespace cassie_irl::analysis {

struct LocomotionTrace {
  double dt = 0.03;                                  // control period (s)
  double com_x0 = 0.0, com_y0 = 0.0;                 // CoM at the reset
  std::vector<double> com_x, com_y, com_vx, com_vy;  // one entry per step walked
  std::vector<double> force_left, force_right;       // vertical ground force on each foot (N)
  bool fell = false;                                 // the episode ended by a fall before its nominal length
};

struct LocomotionMetrics {
  int length = 0;  // steps walked
  bool fell = false;
  double mean_speed = 0.0;                    // m/s, fallen steps count 0
  double mean_speed_walking = 0.0;            // m/s
  double travel = 0.0;                        // m
  double drift_final = 0.0, drift_max = 0.0;  // m
  double lateral_velocity_std = 0.0;          // m/s
  double flight_fraction = 0.0;
};

// throws InvalidArgument when the trace's columns differ in length or nominal_steps < 1
LocomotionMetrics computeLocomotionMetrics(const LocomotionTrace& trace, int nominal_steps, double flight_force = 10.0);

// mean and the half width of its 95 % confidence interval (Student t with n - 1 degrees of
// freedom); half width 0 for one value, NaN mean for none
struct Interval {
  double mean = 0.0, half_width = 0.0;
  int n = 0;
};
Interval meanInterval95(const std::vector<double>& values);
// the two-sided 95 % quantile of Student's t with `dof` degrees of freedom
double studentT95(int dof);

}  // namespace cassie_irl::analysis
