#include "cassie_irl/env/rewards.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::env {
namespace {

double quatDistance(const std::array<double, 4>& q, const Eigen::Vector4d& r) {
  // |q - r| with the sign of r that matches q (q and -q are one rotation)
  double plus = 0.0, minus = 0.0;
  for (int i = 0; i < 4; ++i) {
    plus += (q[i] - r(i)) * (q[i] - r(i));
    minus += (q[i] + r(i)) * (q[i] + r(i));
  }
  return std::sqrt(std::min(plus, minus));
}

}  // namespace

double handReward(const sim::SensorSnapshot& next, const double* action, int act_dim, const HandRewardConfig& c) {
  double a2 = 0.0;
  for (int i = 0; i < act_dim; ++i) a2 += action[i] * action[i];
  return c.speed * next.com_velocity[0] + c.alive - c.control * a2;
}

double pitchOf(const std::array<double, 4>& q) {
  const double s = 2.0 * (q[0] * q[2] - q[3] * q[1]);
  return std::asin(std::clamp(s, -1.0, 1.0));
}

RegulariserTerms regulariserReward(const sim::SensorSnapshot& next, const gait::ReferenceSample& ref,
                                   const Eigen::Vector3d& ref_com_velocity, const model::CassieIndex& ix,
                                   const RegulariserConfig& c) {
  RegulariserTerms t;
  const std::array<double, 4>& q = next.pelvis_orientation;
  if (c.form == RegulariserForm::kPaper) {
    const Eigen::Vector4d q_ref = ref.qpos.segment<4>(ix.pelvis_qpos + 3);
    const std::array<double, 4> qr = {q_ref(0), q_ref(1), q_ref(2), q_ref(3)};
    t.orientation = std::exp(-quatDistance(q, q_ref));
    t.pitch = std::exp(-std::abs(pitchOf(q) - pitchOf(qr)));
    const Eigen::Vector3d v(next.com_velocity[0], next.com_velocity[1], next.com_velocity[2]);
    t.velocity = std::exp(-(v - ref_com_velocity).norm());
  } else {
    const double d = quatDistance(q, Eigen::Vector4d(1, 0, 0, 0));
    t.orientation = std::exp(-d * d);
    const double p = pitchOf(q);
    t.pitch = std::exp(-p * p);
    double e = 0.0;
    for (std::size_t m = 0; m < model::kNumMotors; ++m) {
      const double dv = next.qd[model::kMotorToJoint[m]] - ref.motor_velocity[m];
      e += dv * dv;
    }
    t.velocity = std::exp(-e);
  }
  t.total = t.orientation + t.pitch + t.velocity;
  return t;
}

std::vector<Eigen::Vector3d> referenceComVelocities(const gait::ReferenceTrajectory& r) {
  const int n = r.size();
  std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  if (n < 3 || !(r.control_dt > 0)) return v;
  const Eigen::Vector3d shift(r.forward_progression, 0, 0);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d ahead = k + 1 < n ? r.samples[k + 1].com : Eigen::Vector3d(r.samples[0].com + shift);
    const Eigen::Vector3d behind = k > 0 ? r.samples[k - 1].com : Eigen::Vector3d(r.samples[n - 1].com - shift);
    v[static_cast<std::size_t>(k)] = (ahead - behind) / (2.0 * r.control_dt);
  }
  return v;
}

RewardTermsConfig loadRewardTermsConfig(const YAML::Node& node, const std::string& file, std::ostream* log) {
  RewardTermsConfig c;
  if (!node) {
    if (log) *log << "  reward_terms: imitation only  (default)\n";
    return c;
  }
  if (!node.IsMap()) throw ConfigError("config '" + file + "': reward_terms must be a map of term -> {weight, ...}");
  checkKeys(node, {"imitation", "hand", "learned", "regulariser"}, file, "reward_terms.");
  c.w_imitation = 0.0;
  auto weight = [&](const char* term, double& w) {
    const YAML::Node t = node[term];
    if (!t) return;
    if (!t.IsMap() || !t["weight"]) {
      throw ConfigError("config '" + file + "': reward_terms." + term + " needs a weight, e.g. {weight: 1.0}");
    }
    readKey(t, "weight", w, file, log, std::string("reward_terms.") + term + ".");
    requireRange(w, -1e6, 1e6, file, std::string("reward_terms.") + term + ".weight");
  };
  weight("imitation", c.w_imitation);
  checkKeys(node["imitation"], {"weight"}, file, "reward_terms.imitation.");
  weight("hand", c.w_hand);
  if (const YAML::Node h = node["hand"]) {
    checkKeys(h, {"weight", "speed", "alive", "control"}, file, "reward_terms.hand.");
    readKey(h, "speed", c.hand.speed, file, log, "reward_terms.hand.");
    readKey(h, "alive", c.hand.alive, file, log, "reward_terms.hand.");
    readKey(h, "control", c.hand.control, file, log, "reward_terms.hand.");
    requireRange(c.hand.speed, -1e6, 1e6, file, "reward_terms.hand.speed");
    requireRange(c.hand.alive, -1e6, 1e6, file, "reward_terms.hand.alive");
    requireRange(c.hand.control, -1e6, 1e6, file, "reward_terms.hand.control");
  }
  weight("learned", c.w_learned);
  if (const YAML::Node l = node["learned"]) {
    checkKeys(l, {"weight", "file"}, file, "reward_terms.learned.");
    readKey(l, "file", c.learned_file, file, log, "reward_terms.learned.");
    if (c.learned_file.empty()) {
      throw ConfigError("config '" + file +
                        "': reward_terms.learned needs a file (a cassie_irl_mlp_v1 reward, e.g. "
                        "config/rewards/reward_mlp.yaml)");
    }
  }
  weight("regulariser", c.w_regulariser);
  if (const YAML::Node v = node["regulariser"]) {
    checkKeys(v, {"weight", "form"}, file, "reward_terms.regulariser.");
    std::string form = "paper";
    readKey(v, "form", form, file, log, "reward_terms.regulariser.");
    if (form == "paper")
      c.regulariser.form = RegulariserForm::kPaper;
    else if (form == "code")
      c.regulariser.form = RegulariserForm::kCode;
    else
      throw ConfigError("config '" + file + "': reward_terms.regulariser.form must be paper or code, got '" + form +
                        "'");
  }
  return c;
}

RewardSum::RewardSum(const RewardTermsConfig& config, std::shared_ptr<const gait::ReferenceTrajectory> reference,
                     const model::CassieIndex& index, int obs_dim, int act_dim, bool load_learned)
    : config_(config), reference_(std::move(reference)), index_(index), act_dim_(act_dim) {
  if (!reference_ || reference_->size() == 0) throw InvalidArgument("RewardSum needs a reference trajectory");
  ref_com_velocity_ = referenceComVelocities(*reference_);
  if (!load_learned) return;
  if (!config_.learned_file.empty()) {
    learned_ = std::make_unique<rl::RewardModel>(
        rl::RewardModel::fromFile(sim::resolvePackagePath(config_.learned_file), obs_dim, act_dim));
  } else if (config_.w_learned != 0) {
    throw ConfigError("reward_terms.learned has weight " + std::to_string(config_.w_learned) + " but no file");
  }
}

RewardSum::~RewardSum() = default;
RewardSum::RewardSum(RewardSum&&) noexcept = default;
RewardSum& RewardSum::operator=(RewardSum&&) noexcept = default;

RewardBreakdown RewardSum::evaluate(const double* obs, const double* action, const sim::SensorSnapshot& next,
                                    int reached, double imitation, const double* learned) const noexcept {
  RewardBreakdown b;
  const std::size_t k = static_cast<std::size_t>(reached) % reference_->samples.size();
  b.imitation = imitation;
  b.hand = handReward(next, action, act_dim_, config_.hand);
  b.regulariser_terms =
      regulariserReward(next, reference_->samples[k], ref_com_velocity_[k], index_, config_.regulariser);
  b.regulariser = b.regulariser_terms.total;
  b.learned = learned ? *learned : learned_ ? learned_->evaluate(obs, action) : std::nan("");
  b.total = config_.w_imitation * b.imitation + config_.w_hand * b.hand + config_.w_regulariser * b.regulariser +
            (config_.w_learned != 0 ? config_.w_learned * b.learned : 0.0);
  return b;
}

std::string RewardSum::describe() const {
  std::ostringstream s;
  auto add = [&](double w, const std::string& name) {
    if (w == 0) return;
    if (s.tellp() > 0) s << " + ";
    s << w << "*" << name;
  };
  add(config_.w_imitation, "r_I");
  add(config_.w_hand, "r_h");
  add(config_.w_learned, "r_theta(" + config_.learned_file + ")");
  add(config_.w_regulariser,
      std::string("r_v(") + (config_.regulariser.form == RegulariserForm::kPaper ? "paper" : "code") + ")");
  return s.str().empty() ? "0" : s.str();
}

}  // namespace cassie_irl::env
