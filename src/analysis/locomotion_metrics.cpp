#include "cassie_irl/analysis/locomotion_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::analysis {

LocomotionMetrics computeLocomotionMetrics(const LocomotionTrace& t, int nominal_steps, double flight_force) {
  const std::size_t n = t.com_x.size();
  if (t.com_y.size() != n || t.com_vx.size() != n || t.com_vy.size() != n || t.force_left.size() != n ||
      t.force_right.size() != n) {
    throw InvalidArgument("a locomotion trace needs columns of one length (com_x has " + std::to_string(n) + ")");
  }
  if (nominal_steps < 1) throw InvalidArgument("nominal_steps must be >= 1");
  LocomotionMetrics m;
  m.length = static_cast<int>(n);
  m.fell = t.fell;
  if (n == 0) return m;
  double sum_vx = 0.0, sum_vy = 0.0, sum_vy2 = 0.0;
  int flight = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sum_vx += t.com_vx[k];
    sum_vy += t.com_vy[k];
    sum_vy2 += t.com_vy[k] * t.com_vy[k];
    m.drift_max = std::max(m.drift_max, std::abs(t.com_y[k] - t.com_y0));
    if (t.force_left[k] < flight_force && t.force_right[k] < flight_force) ++flight;
  }
  m.mean_speed = sum_vx / std::max<double>(nominal_steps, static_cast<double>(n));
  m.mean_speed_walking = sum_vx / n;
  m.travel = t.com_x.back() - t.com_x0;
  m.drift_final = std::abs(t.com_y.back() - t.com_y0);
  const double mean_vy = sum_vy / n;
  m.lateral_velocity_std = std::sqrt(std::max(0.0, sum_vy2 / n - mean_vy * mean_vy));
  m.flight_fraction = static_cast<double>(flight) / n;
  return m;
}

double studentT95(int dof) {
  // two-sided 95 % quantiles of Student's t; the normal 1.96 beyond the table
  static const double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                  2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                  2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return kTable[dof - 1];
  return dof <= 60 ? 2.000 : dof <= 120 ? 1.980 : 1.960;
}

Interval meanInterval95(const std::vector<double>& v) {
  Interval r;
  r.n = static_cast<int>(v.size());
  if (v.empty()) {
    r.mean = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double sum = 0.0;
  for (double x : v) sum += x;
  r.mean = sum / v.size();
  if (v.size() < 2) return r;
  double ss = 0.0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  const double sd = std::sqrt(ss / (v.size() - 1));
  r.half_width = studentT95(r.n - 1) * sd / std::sqrt(static_cast<double>(v.size()));
  return r;
}

}  // namespace cassie_irl::analysis
