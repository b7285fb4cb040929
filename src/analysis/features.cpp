#include "cassie_irl/analysis/features.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::analysis {
namespace {

using model::kNumJoints;
using model::kNumLegs;
using model::kNumMotors;

// canonical order of the groups; the index is what FeatureSet::group_ids_ stores
enum GroupId {
  kState,
  kAction,
  kActionNorm,
  kLegRoll,
  kLegPitch,
  kPelvisPitch,
  kHipYaw,
  kFootPitch,
  kFootForce,
  kComVelocity,
  kComAngularMomentum,
  kComToFeetCenter,
  kNumGroups
};

const std::vector<std::string> kLeftRight = {"left", "right"};
const std::vector<std::string> kHeadingAxes = {"sagittal", "lateral", "vertical"};

template <typename Table>
std::vector<std::string> names(const Table& table) {
  return std::vector<std::string>(table.begin(), table.end());
}

// name, unit, components and description of every group, canonical order
const std::vector<FeatureGroup>& groupTable() {
  static const std::vector<FeatureGroup> table = [] {
    std::vector<FeatureGroup> t(kNumGroups);
    t[kState] = {"state", "rad", kNumJoints, 0, names(model::kJointNames), "state joint positions"};
    t[kAction] = {
        "action", "rad", kNumMotors, 0, names(model::kMotorNames), "policy residual on the reference motor targets"};
    t[kActionNorm] = {"action_norm", "rad", 1, 0, {"norm"}, "Euclidean norm of the action"};
    t[kLegRoll] = {"leg_roll", "rad",      kNumLegs,
                   0,          kLeftRight, "hip-to-foot angle in the pelvis y-z plane, positive towards the left"};
    t[kLegPitch] = {"leg_pitch", "rad",      kNumLegs,
                    0,           kLeftRight, "hip-to-foot angle in the pelvis x-z plane, positive foot behind the hip"};
    t[kPelvisPitch] = {"pelvis_pitch", "rad", 1, 0, {"pitch"}, "pelvis pitch, positive nose down"};
    t[kHipYaw] = {"hip_yaw", "rad", kNumLegs, 0, kLeftRight, "hip yaw joints"};
    t[kFootPitch] = {"foot_pitch", "rad", kNumLegs, 0, kLeftRight, "toe axis below the horizontal, positive toe down"};
    t[kFootForce] = {"foot_force", "N", kNumLegs, 0, kLeftRight, "vertical ground reaction force"};
    t[kComVelocity] = {"com_velocity", "m/s", 3, 0, kHeadingAxes, "CoM velocity, heading frame"};
    t[kComAngularMomentum] = {
        "com_angular_momentum", "kg m^2/s", 3, 0, kHeadingAxes, "angular momentum about the CoM, heading frame"};
    t[kComToFeetCenter] = {
        "com_to_feet_center", "m", 3, 0, kHeadingAxes, "CoM minus the midpoint of the feet, heading frame"};
    return t;
  }();
  return table;
}

template <typename Values>
bool finite(const Values& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// a world vector in the heading frame (the world turned by the pelvis yaw)
std::array<double, 3> toHeading(const double* v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]};
}

// the foot touch box's long axis: scripts/gen_cassie_model.py turns its x axis from the heel to
// the toe of the contact capsule (checked by the feature tests: a pelvis pitched nose down pitches
// the feet toe down)
constexpr double kToeSign = 1.0;

}  // namespace

const std::vector<std::string>& allFeatureGroupNames() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> n;
    for (const FeatureGroup& g : groupTable()) n.push_back(g.name);
    return n;
  }();
  return all;
}

FeatureSet::FeatureSet(const std::vector<std::string>& groups, const std::string& robot_model) {
  model_ = model::loadMjcf(sim::resolvePath(robot_model)).model;
  data_ = model::makeData(model_.get());
  index_ = model::CassieIndex::resolve(model_.get(), false);
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    hip_body_[l] = model::requireId(model_.get(), mjOBJ_BODY, std::string(model::kJointLinks[l * 7]));
    foot_touch_site_[l] = model::requireId(model_.get(), mjOBJ_SITE, std::string(model::kFootSites[l]) + "_touch");
  }
  const std::vector<std::string>& all = allFeatureGroupNames();
  const std::vector<std::string>& wanted = groups.empty() ? all : groups;
  for (const std::string& name : wanted) {
    const auto it = std::find(all.begin(), all.end(), name);
    if (it == all.end()) {
      std::string list;
      for (const std::string& n : all) list += (list.empty() ? "" : ", ") + n;
      throw ConfigError("unknown feature group '" + name + "'; the groups are: " + list);
    }
    const int id = static_cast<int>(it - all.begin());
    if (std::find(group_ids_.begin(), group_ids_.end(), id) != group_ids_.end()) {
      throw ConfigError("feature group '" + name + "' is listed twice; name each group once");
    }
    FeatureGroup g = groupTable()[id];
    g.offset = dim_;
    dim_ += g.dim;
    groups_.push_back(std::move(g));
    group_ids_.push_back(id);
  }
}

int FeatureSet::groupIndex(const std::string& name) const {
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    if (groups_[i].name == name) return static_cast<int>(i);
  }
  std::string list;
  for (const FeatureGroup& g : groups_) list += (list.empty() ? "" : ", ") + g.name;
  throw ConfigError("feature group '" + name + "' is not in this feature set (" + list + ")");
}

std::vector<std::string> FeatureSet::dimensionNames() const {
  std::vector<std::string> out;
  for (const FeatureGroup& g : groups_) {
    for (const std::string& c : g.components) out.push_back(g.dim == 1 ? g.name : g.name + "." + c);
  }
  return out;
}

std::vector<std::string> FeatureSet::dimensionUnits() const {
  std::vector<std::string> out;
  for (const FeatureGroup& g : groups_) out.insert(out.end(), g.dim, g.unit);
  return out;
}

LocomotionFeatures FeatureSet::computeAll(const sim::SensorSnapshot& s, const MotorAction& action) {
  if (!finite(s.q) || !finite(s.pelvis_position) || !finite(s.pelvis_orientation) || !finite(s.com_position) ||
      !finite(s.com_velocity) || !finite(s.angular_momentum) || !finite(s.foot_wrench[0]) ||
      !finite(s.foot_wrench[1])) {
    throw InvalidArgument(
        "features: the robot reading holds a non-finite value (joint positions, "
        "pelvis pose, CoM or foot wrench); drop that sample before the analysis");
  }
  if (!finite(action)) {
    throw InvalidArgument("features: the action holds a non-finite value; drop that sample");
  }
  const auto& pq = s.pelvis_orientation;
  const double qn = std::sqrt(pq[0] * pq[0] + pq[1] * pq[1] + pq[2] * pq[2] + pq[3] * pq[3]);
  if (qn < 1e-9) {
    throw InvalidArgument(
        "features: the pelvis quaternion is zero; a reading needs its "
        "orientation (w, x, y, z), e.g. 1 0 0 0 upright");
  }
  const double w = pq[0] / qn, x = pq[1] / qn, y = pq[2] / qn, z = pq[3] / qn;

  // forward kinematics of the robot at this reading (the passive rods stay at their defaults:
  // no body on the pelvis-to-foot chain depends on them)
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  std::copy_n(m->qpos0, m->nq, d->qpos);
  std::copy_n(s.pelvis_position.begin(), 3, d->qpos + index_.pelvis_qpos);
  d->qpos[index_.pelvis_qpos + 3] = w, d->qpos[index_.pelvis_qpos + 4] = x;
  d->qpos[index_.pelvis_qpos + 5] = y, d->qpos[index_.pelvis_qpos + 6] = z;
  for (std::size_t j = 0; j < kNumJoints; ++j) d->qpos[index_.joint_qpos[j]] = s.q[j];
  mj_kinematics(m, d);

  LocomotionFeatures f;
  f.state = s.q;
  f.action = action;
  f.action_norm = std::sqrt(std::inner_product(action.begin(), action.end(), action.begin(), 0.0));
  f.pelvis_yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  f.pelvis_pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  f.hip_yaw = {s.q[1], s.q[8]};

  const mjtNum* rp = d->xmat + 9 * index_.pelvis_body;  // pelvis to world, row-major
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    const mjtNum* foot = d->site_xpos + 3 * index_.foot_site[l];
    const mjtNum* hip = d->xpos + 3 * hip_body_[l];
    std::copy_n(foot, 3, f.foot_point[l].begin());
    mjtNum world[3], v[3];
    mju_sub3(world, foot, hip);
    mju_mulMatTVec(v, rp, world, 3, 3);  // into the pelvis frame
    f.leg_roll[l] = std::atan2(v[1], -v[2]);
    f.leg_pitch[l] = std::atan2(-v[0], -v[2]);
    // toe axis in the world: the touch box's x axis is column 0 of its site matrix
    const mjtNum* rs = d->site_xmat + 9 * foot_touch_site_[l];
    const double tz = kToeSign * rs[6];
    f.foot_pitch[l] = std::asin(std::clamp(-tz, -1.0, 1.0));
    f.foot_force[l] = s.foot_wrench[l][2];
  }
  f.com_velocity = toHeading(s.com_velocity.data(), f.pelvis_yaw);
  f.com_angular_momentum = toHeading(s.angular_momentum.data(), f.pelvis_yaw);
  double rel[3];
  for (int a = 0; a < 3; ++a) rel[a] = s.com_position[a] - 0.5 * (f.foot_point[0][a] + f.foot_point[1][a]);
  f.com_to_feet_center = toHeading(rel, f.pelvis_yaw);
  return f;
}

void FeatureSet::flatten(const LocomotionFeatures& f, double* out) const {
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    double* o = out + groups_[i].offset;
    switch (group_ids_[i]) {
      case kState:
        std::copy(f.state.begin(), f.state.end(), o);
        break;
      case kAction:
        std::copy(f.action.begin(), f.action.end(), o);
        break;
      case kActionNorm:
        o[0] = f.action_norm;
        break;
      case kLegRoll:
        std::copy(f.leg_roll.begin(), f.leg_roll.end(), o);
        break;
      case kLegPitch:
        std::copy(f.leg_pitch.begin(), f.leg_pitch.end(), o);
        break;
      case kPelvisPitch:
        o[0] = f.pelvis_pitch;
        break;
      case kHipYaw:
        std::copy(f.hip_yaw.begin(), f.hip_yaw.end(), o);
        break;
      case kFootPitch:
        std::copy(f.foot_pitch.begin(), f.foot_pitch.end(), o);
        break;
      case kFootForce:
        std::copy(f.foot_force.begin(), f.foot_force.end(), o);
        break;
      case kComVelocity:
        std::copy(f.com_velocity.begin(), f.com_velocity.end(), o);
        break;
      case kComAngularMomentum:
        std::copy(f.com_angular_momentum.begin(), f.com_angular_momentum.end(), o);
        break;
      case kComToFeetCenter:
        std::copy(f.com_to_feet_center.begin(), f.com_to_feet_center.end(), o);
        break;
      default:
        break;
    }
  }
}

void FeatureSet::compute(const sim::SensorSnapshot& s, const MotorAction& action, double* out) {
  flatten(computeAll(s, action), out);
}

std::vector<double> FeatureSet::compute(const sim::SensorSnapshot& s, const MotorAction& action) {
  std::vector<double> out(dim_);
  compute(s, action, out.data());
  return out;
}

}  // namespace cassie_irl::analysis
