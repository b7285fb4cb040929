#include "cassie_irl/gait/reference_trajectory.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/gait/cassie_ik.h"
#include "cassie_irl/model/inverse_dynamics.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::gait {
namespace {

constexpr const char* kMagic = "# cassie_irl reference trajectory v3";
constexpr const char* kMagicV2 = "# cassie_irl reference trajectory v2";  // no joint names
constexpr const char* kMagicV1 = "# cassie_irl reference trajectory v1";  // no velocity / torque columns
// the most generalised coordinates a file may declare (Cassie's model: nq 35, nv 32)
constexpr int kMaxCoordinates = 1000;

IkTarget targetFor(const GaitSample& g, const CassieIk& ik) {
  IkTarget t;
  t.pelvis_position = g.pelvis_position;
  for (int leg = 0; leg < 2; ++leg) {
    t.feet[leg].position = g.foot_position[leg] + Eigen::Vector3d(0, 0, ik.footPointHeight());
    t.feet[leg].heading = 0.0;
  }
  return t;
}

// the feed-forward torque per motor from the inverse dynamics of the cycle (q-hat-dd by central
// differences of q-hat-dot, the cycle being periodic; the stance feet of the contact schedule
// carry the robot, line feet with pitch and yaw moments), within the motors' torque limits; and
// the velocity targets q-hat-dot
void addPdFeedforward(const CassieIk& ik, ReferenceTrajectory& traj, ReferenceReport* rep) {
  const mjModel* m = ik.model();
  const model::CassieIndex& ix = ik.index();
  model::MjDataPtr d = model::makeData(m);
  const int n = traj.size();
  for (int i = 0; i < n; ++i) {
    ReferenceSample& s = traj.samples[i];
    const Eigen::VectorXd qacc =
        (traj.samples[(i + 1) % n].qvel - traj.samples[(i + n - 1) % n].qvel) / (2 * traj.control_dt);
    std::copy(s.qpos.data(), s.qpos.data() + s.qpos.size(), d->qpos);
    std::copy(s.qvel.data(), s.qvel.data() + s.qvel.size(), d->qvel);
    const model::InverseDynamicsResult id = model::cassieInverseDynamics(m, d.get(), ix, qacc, s.stance, true);
    for (std::size_t k = 0; k < model::kNumMotors; ++k) {
      const double limit = model::motorSpec(k).outputTorqueLimit();
      const double tau = std::clamp(id.motor_torque[k], -limit, limit);
      rep->max_feedforward_torque = std::max(rep->max_feedforward_torque, std::abs(id.motor_torque[k]));
      s.motor_torque[k] = tau;
      s.motor_velocity[k] = s.qvel(ix.motor_dof[k]);
    }
    rep->max_dynamics_residual = std::max(rep->max_dynamics_residual, id.residual);
  }
}

constexpr const char* kJointTypeNames[] = {"free", "ball", "slide", "hinge"};
int qposWidth(int type) { return type == mjJNT_FREE ? 7 : type == mjJNT_BALL ? 4 : 1; }
int dofWidth(int type) { return type == mjJNT_FREE ? 6 : type == mjJNT_BALL ? 3 : 1; }

// the layout of the project's own model, which every v1/v2 file was made for; loaded once
const std::vector<JointAddress>* projectLayout() {
  static const std::optional<std::vector<JointAddress>> layout = []() -> std::optional<std::vector<JointAddress>> {
    try {
      const model::LoadedModel lm = model::loadMjcf(sim::resolvePackagePath("urdf/cassie.xml"));
      return jointLayout(lm.model.get());
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }();
  return layout ? &*layout : nullptr;
}

std::string describe(const JointAddress& j) {
  return "'" + j.name + "' (" + kJointTypeNames[j.type] + ", qpos " + std::to_string(j.qpos) + ")";
}

}  // namespace

std::vector<JointAddress> jointLayout(const mjModel* m) {
  std::vector<JointAddress> out;
  for (int j = 0; j < m->njnt; ++j) {
    const char* n = mj_id2name(m, mjOBJ_JOINT, j);
    std::string name = n && *n ? n : "_joint" + std::to_string(j);
    out.push_back({name, m->jnt_type[j], m->jnt_qposadr[j], m->jnt_dofadr[j]});
  }
  return out;
}

void ReferenceTrajectory::matchModel(const mjModel* m, const std::string& model_file) {
  const std::string what = "reference trajectory" + (source.empty() ? std::string() : " '" + source + "'");
  const std::vector<JointAddress>* mine = joints.empty() ? projectLayout() : &joints;
  if (!mine) {
    // a v1/v2 file and no urdf/cassie.xml to read its layout from: the sizes are all there is
    if (nq != m->nq || nv != m->nv) {
      throw ConfigError(what + " has nq = " + std::to_string(nq) + ", nv = " + std::to_string(nv) +
                        " but the simulation model has nq = " + std::to_string(m->nq) +
                        ", nv = " + std::to_string(m->nv) + "; regenerate it with make_gait for this model");
    }
    return;
  }
  const std::vector<JointAddress> theirs = jointLayout(m);
  if (*mine == theirs) {
    if (joints.empty()) joints = theirs;
    return;
  }
  const std::string file_layout =
      joints.empty() ? "the project's urdf/cassie.xml (the file names no joints)" : "the model it was made for";
  auto refuse = [&](const std::string& why) {
    throw ConfigError(what + " does not fit the model '" + model_file + "': " + why +
                      ". The trajectory's qpos/qvel follow the joints of " + file_layout +
                      "; name the model's joints as the project does (a model_map for a foreign model) or "
                      "regenerate the trajectory with make_gait --model for this model");
  };
  std::map<std::string, const JointAddress*> by_name;
  for (const JointAddress& j : *mine) by_name[j.name] = &j;
  for (const JointAddress& j : theirs) {
    const auto it = by_name.find(j.name);
    if (it == by_name.end()) refuse("the model's joint " + describe(j) + " has no namesake in the trajectory");
    if (it->second->type != j.type) {
      refuse("joint '" + j.name + "' is a " + kJointTypeNames[j.type] + " joint in the model but a " +
             kJointTypeNames[it->second->type] + " joint in the trajectory");
    }
  }
  std::set<std::string> model_names;
  for (const JointAddress& j : theirs) model_names.insert(j.name);
  for (const JointAddress& j : *mine) {
    if (!model_names.count(j.name)) refuse("the trajectory's joint " + describe(j) + " is not in the model");
  }
  if (nq != m->nq || nv != m->nv) {
    refuse("nq/nv " + std::to_string(nq) + "/" + std::to_string(nv) + " against the model's " + std::to_string(m->nq) +
           "/" + std::to_string(m->nv));
  }
  // every joint maps: the same motion in the model's order
  for (ReferenceSample& s : samples) {
    Eigen::VectorXd qpos(m->nq), qvel(m->nv);
    for (const JointAddress& j : theirs) {
      const JointAddress& f = *by_name.at(j.name);
      qpos.segment(j.qpos, qposWidth(j.type)) = s.qpos.segment(f.qpos, qposWidth(j.type));
      qvel.segment(j.dof, dofWidth(j.type)) = s.qvel.segment(f.dof, dofWidth(j.type));
    }
    s.qpos = qpos;
    s.qvel = qvel;
  }
  joints = theirs;
}

std::shared_ptr<const ReferenceTrajectory> referenceForModel(std::shared_ptr<const ReferenceTrajectory> t,
                                                             const mjModel* m, const std::string& model_file) {
  if (!t->joints.empty() && t->joints == jointLayout(m)) return t;
  auto copy = std::make_shared<ReferenceTrajectory>(*t);
  copy->matchModel(m, model_file);
  return copy;
}

sim::MotorCommand referenceCommand(const ReferenceSample& s, const double* delta_q, const sim::MotorArray* lower,
                                   const sim::MotorArray* upper) {
  sim::MotorArray q{};
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    q[k] = s.motor_target[k] + (delta_q ? delta_q[k] : 0.0);
    if (lower && upper) q[k] = std::clamp(q[k], (*lower)[k], (*upper)[k]);
  }
  sim::MotorCommand t = sim::MotorCommand::withDefaultGains(q);
  t.qd = s.motor_velocity;
  t.tau_ff = s.motor_torque;
  return t;
}

ReferenceTrajectory buildReference(const GaitParams& params, const CassieIk& ik, ReferenceReport* report) {
  const GaitGenerator gen(params);
  ReferenceTrajectory traj;
  const mjModel* m = ik.model();
  traj.joints = jointLayout(m);
  traj.nq = m->nq;
  traj.nv = m->nv;
  traj.control_dt = params.control_dt;
  traj.forward_progression = params.stride;
  traj.params = params;
  ReferenceReport rep;
  Eigen::VectorXd q = ik.standingQpos();
  // two passes over the first sample settle the warm start before recording
  for (int i = -1; i < params.samples_per_cycle; ++i) {
    const double t = std::max(0, i) * params.control_dt;
    const GaitSample g = gen.sample(t);
    const IkTarget target = targetFor(g, ik);
    const IkResult res = ik.solve(target, q);
    if (i < 0) continue;
    rep.all_converged &= res.converged;
    rep.within_limits &= res.within_limits;
    rep.max_foot_error = std::max(rep.max_foot_error, res.foot_position_error);
    rep.max_foot_orientation_error = std::max(rep.max_foot_orientation_error, res.foot_orientation_error);
    rep.max_loop_violation = std::max(rep.max_loop_violation, res.loop_violation);
    ReferenceSample s;
    s.phase = g.phase;
    s.time = t;
    s.qpos = q;
    s.qvel = ik.velocity(target, q, g.pelvis_velocity, Eigen::Vector3d::Zero(), g.foot_velocity);
    const model::CassieIndex& ix = ik.index();
    for (std::size_t k = 0; k < model::kNumMotors; ++k) s.motor_target[k] = q(ix.motor_qpos[k]);
    s.com = ik.com(q);
    s.stance = g.stance;
    traj.samples.push_back(std::move(s));
  }
  if (params.pd_feedforward) addPdFeedforward(ik, traj, &rep);
  if (report) *report = rep;
  return traj;
}

void ReferenceTrajectory::save(const std::string& path) const {
  AtomicFileWriter out(path);  // the previous file stays until the whole trajectory is written
  std::ostream& f = out.stream();
  f << kMagic << "\n";
  f << "# nq: " << nq << "\n# nv: " << nv << "\n# samples: " << size() << "\n";
  for (const JointAddress& j : joints) {
    f << "# joint: " << j.name << " " << kJointTypeNames[j.type] << " " << j.qpos << " " << j.dof << "\n";
  }
  f << std::setprecision(12);
  f << "# control_dt: " << control_dt << "\n# forward_progression: " << forward_progression << "\n";
  f << "# gait.samples_per_cycle: " << params.samples_per_cycle << "\n"
    << "# gait.stride: " << params.stride << "\n# gait.step_height: " << params.step_height << "\n"
    << "# gait.pelvis_height: " << params.pelvis_height << "\n"
    << "# gait.lateral_sway: " << params.lateral_sway << "\n"
    << "# gait.foot_spacing: " << params.foot_spacing << "\n"
    << "# gait.swing_fraction: " << params.swing_fraction << "\n"
    << "# gait.foot_x_offset: " << params.foot_x_offset << "\n"
    << "# gait.pd_feedforward: " << (params.pd_feedforward ? 1 : 0) << "\n";
  f << "phase,time";
  for (int i = 0; i < nq; ++i) f << ",qpos" << i;
  for (int i = 0; i < nv; ++i) f << ",qvel" << i;
  for (auto name : model::kMotorNames) f << ",target_" << name;
  f << ",com_x,com_y,com_z,stance_left,stance_right";
  for (auto name : model::kMotorNames) f << ",vel_" << name;
  for (auto name : model::kMotorNames) f << ",tau_" << name;
  f << "\n";
  for (const ReferenceSample& s : samples) {
    f << s.phase << "," << s.time;
    for (int i = 0; i < nq; ++i) f << "," << s.qpos(i);
    for (int i = 0; i < nv; ++i) f << "," << s.qvel(i);
    for (double v : s.motor_target) f << "," << v;
    f << "," << s.com.x() << "," << s.com.y() << "," << s.com.z() << "," << s.stance[0] << "," << s.stance[1];
    for (double v : s.motor_velocity) f << "," << v;
    for (double v : s.motor_torque) f << "," << v;
    f << "\n";
  }
  out.commit();
}

ReferenceTrajectory ReferenceTrajectory::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) {
    throw ConfigError("reference trajectory '" + path +
                      "' does not exist or cannot be read; "
                      "make one with make_gait (see the README) or point the config at "
                      "config/gait/walk.traj (" +
                      sim::pathLookupRule() + ")");
  }
  auto fail = [&](int line, const std::string& what) {
    throw ConfigError("reference trajectory '" + path + "', line " + std::to_string(line) + ": " + what);
  };
  std::string line;
  int lineno = 1;
  if (!std::getline(f, line) || (line != kMagic && line != kMagicV2 && line != kMagicV1)) {
    fail(1, "not a cassie_irl reference trajectory (expected the first line '" + std::string(kMagic) + "')");
  }
  const bool v1 = line == kMagicV1;
  std::map<std::string, std::string> meta;
  std::vector<JointAddress> joints;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.rfind("# ", 0) != 0) break;
    if (line.rfind("# joint: ", 0) == 0) {
      std::istringstream js(line.substr(9));
      JointAddress j;
      std::string type, extra;
      long qpos = -1, dof = -1;
      if (!(js >> j.name >> type >> qpos >> dof) || (js >> extra)) {
        fail(lineno, "a joint line must read '# joint: NAME TYPE QPOS DOF'");
      }
      const auto* end = std::end(kJointTypeNames);
      const auto* it = std::find(std::begin(kJointTypeNames), end, type);
      if (it == end) fail(lineno, "joint type '" + type + "' is not free, ball, slide or hinge");
      if (qpos < 0 || dof < 0 || qpos > kMaxCoordinates || dof > kMaxCoordinates) {
        fail(lineno, "joint addresses must lie in [0, " + std::to_string(kMaxCoordinates) + "]");
      }
      j.type = static_cast<int>(it - std::begin(kJointTypeNames));
      j.qpos = static_cast<int>(qpos);
      j.dof = static_cast<int>(dof);
      joints.push_back(j);
      continue;
    }
    const auto colon = line.find(": ");
    if (colon != std::string::npos) meta[line.substr(2, colon - 2)] = line.substr(colon + 2);
  }
  const int header_lines = lineno;
  ReferenceTrajectory t;
  try {
    t.nq = std::stoi(meta.at("nq"));
    t.nv = std::stoi(meta.at("nv"));
    t.control_dt = std::stod(meta.at("control_dt"));
    t.forward_progression = std::stod(meta.at("forward_progression"));
    // the gait keys are numbers; a count or a flag read as a double is checked before the
    // conversion (a double beyond int's range does not convert)
    auto opt = [&](const char* k, auto& v) {
      if (!meta.count(k)) return;
      using T = std::decay_t<decltype(v)>;
      double d = 0.0;
      try {
        d = std::stod(meta[k]);
      } catch (const std::exception&) {
        fail(header_lines, std::string("the header's ") + k + ": '" + meta[k] + "' is not a number");
      }
      if constexpr (std::is_same_v<T, bool>) {
        if (d != 0.0 && d != 1.0)
          fail(header_lines, std::string("the header's ") + k + ": '" + meta[k] + "' is not 0 or 1");
      } else if constexpr (std::is_integral_v<T>) {
        if (!(d >= 1 && d <= 1e6) || d != std::floor(d)) {
          fail(header_lines, std::string("the header's ") + k + ": '" + meta[k] + "' is not a count in [1, 1e6]");
        }
      } else if (!std::isfinite(d)) {
        fail(header_lines, std::string("the header's ") + k + ": '" + meta[k] + "' is not a finite number");
      }
      v = static_cast<T>(d);
    };
    opt("gait.samples_per_cycle", t.params.samples_per_cycle);
    opt("gait.stride", t.params.stride);
    opt("gait.step_height", t.params.step_height);
    opt("gait.pelvis_height", t.params.pelvis_height);
    opt("gait.lateral_sway", t.params.lateral_sway);
    opt("gait.foot_spacing", t.params.foot_spacing);
    opt("gait.swing_fraction", t.params.swing_fraction);
    opt("gait.foot_x_offset", t.params.foot_x_offset);
    t.params.pd_feedforward = false;  // files written before the option held a-hat = q-hat
    opt("gait.pd_feedforward", t.params.pd_feedforward);
    t.params.control_dt = t.control_dt;
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception&) {
    fail(lineno, "the header lacks nq, nv, control_dt or forward_progression, or one is not a number");
  }
  // bounded, so that the column count below cannot overflow and a period is finite
  if (t.nq <= 0 || t.nv <= 0 || t.nq > kMaxCoordinates || t.nv > kMaxCoordinates) {
    fail(header_lines, "nq and nv must lie in [1, " + std::to_string(kMaxCoordinates) + "], got nq " +
                           std::to_string(t.nq) + ", nv " + std::to_string(t.nv));
  }
  if (!(t.control_dt > 0 && t.control_dt <= 1.0) || !std::isfinite(t.forward_progression)) {
    fail(header_lines, "control_dt must lie in (0, 1] s and forward_progression be finite");
  }
  const int columns = 2 + t.nq + t.nv + static_cast<int>(model::kNumMotors) * (v1 ? 1 : 3) + 3 + 2;
  // `line` holds the column-name header
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || !std::isfinite(x)) fail(lineno, "value '" + cell + "' is not a finite number");
      v.push_back(x);
    }
    if (static_cast<int>(v.size()) != columns) {
      fail(lineno, "has " + std::to_string(v.size()) + " columns, expected " + std::to_string(columns) +
                       " (phase, time, qpos[nq], qvel[nv], 10 motor targets, com[3], 2 stance flags" +
                       std::string(v1 ? ")" : ", 10 motor velocities, 10 motor torques)"));
    }
    ReferenceSample s;
    int c = 0;
    s.phase = v[c++];
    s.time = v[c++];
    s.qpos = Eigen::Map<Eigen::VectorXd>(v.data() + c, t.nq);
    c += t.nq;
    s.qvel = Eigen::Map<Eigen::VectorXd>(v.data() + c, t.nv);
    c += t.nv;
    for (double& m : s.motor_target) m = v[c++];
    s.com = Eigen::Vector3d(v[c], v[c + 1], v[c + 2]);
    c += 3;
    s.stance = {v[c] != 0.0, v[c + 1] != 0.0};
    c += 2;
    if (!v1) {
      for (double& m : s.motor_velocity) m = v[c++];
      for (double& m : s.motor_torque) m = v[c++];
    }
    t.samples.push_back(std::move(s));
  }
  // a file cut at a row boundary parses: only the header's count tells it is short
  if (meta.count("samples")) {
    std::size_t used = 0;
    long declared = -1;
    try {
      declared = std::stol(meta["samples"], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != meta["samples"].size() || declared < 0) {
      fail(header_lines, "the header's samples: '" + meta["samples"] + "' is not a count");
    }
    if (declared != t.size()) {
      fail(lineno, "holds " + std::to_string(t.size()) +
                       " sample rows but its header says samples: " + std::to_string(declared) +
                       " (the file was cut short or edited); regenerate it with make_gait "
                       "or restore it (e.g. git checkout " +
                       path + ")");
    }
  } else if (!v1) {
    fail(header_lines, "the header lacks samples: (the row count); regenerate the file with make_gait");
  }
  if (t.size() < 4) fail(lineno, "holds " + std::to_string(t.size()) + " samples; a cycle needs at least 4");
  if (!joints.empty()) {
    // the joints must tile qpos and qvel exactly: a remap reads every coordinate through them
    std::vector<int> qcover(t.nq, 0), vcover(t.nv, 0);
    for (const JointAddress& j : joints) {
      if (j.qpos + qposWidth(j.type) > t.nq || j.dof + dofWidth(j.type) > t.nv) {
        fail(header_lines,
             "joint '" + j.name + "' lies beyond nq " + std::to_string(t.nq) + " / nv " + std::to_string(t.nv));
      }
      for (int i = 0; i < qposWidth(j.type); ++i) ++qcover[j.qpos + i];
      for (int i = 0; i < dofWidth(j.type); ++i) ++vcover[j.dof + i];
    }
    const bool tiled = std::all_of(qcover.begin(), qcover.end(), [](int c) { return c == 1; }) &&
                       std::all_of(vcover.begin(), vcover.end(), [](int c) { return c == 1; });
    if (!tiled) fail(header_lines, "the joint lines do not cover each qpos and qvel coordinate exactly once");
  }
  t.joints = std::move(joints);
  t.source = path;
  return t;
}

}  // namespace cassie_irl::gait
