// The model adapter and the checks that keep a Cassie model the project did not write from
// running silently wrong: a renamed copy of the project's own model (hyphenated names, its IMU
// and foot sites and its sensors removed, as Menagerie's model has them) loads through a name map
// with the same dynamics; a model with another body order gets the reference remapped by joint
// name (the loops then close) or refused; a stripped model is refused in one error naming every
// missing element; a pelvis placed at another height hangs at the commanded height; a missing
// mesh of a foreign model names the asset. Nothing here reads /work/shared: the foreign models are
// made from urdf/cassie.xml by the tests.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <string>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/loop_closure.h"
#include "cassie_irl/model/model_adapter.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;
namespace fs = std::filesystem;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string hyphenate(std::string s) {
  for (char& c : s) c = c == '_' ? '-' : c;
  return s;
}

// a fresh folder per test (the model cache inside it, so tests never share generated files)
class ModelAdapter : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cassie_irl_adapter_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    setenv("CASSIE_IRL_MODEL_CACHE", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override {
    unsetenv("CASSIE_IRL_MODEL_CACHE");
    fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // urdf/cassie.xml with every name hyphenated (left_hip_roll -> left-hip-roll), the pelvis called
  // cassie-pelvis with an unnamed free joint, and the IMU and foot sites and all sensors removed:
  // what a foreign Cassie MJCF looks like to the loader
  static std::string foreignText(const std::string& pelvis_pos = "0 0 1.0") {
    std::string x = readText("urdf/cassie.xml");
    static const std::regex kRef(R"re(\b(name|joint|body1|body2|site|objname|body)="([A-Za-z0-9_]+)")re");
    x = std::regex_replace(
        x, std::regex(R"re(<site name="(imu|left_foot|right_foot|left_foot_touch|right_foot_touch)"[^>]*/>\s*)re"), "");
    x = std::regex_replace(x, std::regex(R"(<sensor>[\s\S]*</sensor>\s*)"), "");
    std::string out;
    auto begin = std::sregex_iterator(x.begin(), x.end(), kRef);
    std::size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
      out += x.substr(last, it->position() - last);
      out += (*it)[1].str() + "=\"" + hyphenate((*it)[2].str()) + "\"";
      last = it->position() + it->length();
    }
    out += x.substr(last);
    out = std::regex_replace(out, std::regex(R"(<body name="pelvis" pos="0 0 1.0">)"),
                             "<body name=\"cassie-pelvis\" pos=\"" + pelvis_pos + "\">");
    out = std::regex_replace(out, std::regex(R"(<freejoint name="pelvis"/>)"), "<freejoint/>");
    return out;
  }

  // the name map of foreignText's model: every body, joint, actuator, named geom and loop of the
  // project's model to its hyphenated namesake; the sites given by body and offset (the
  // project's values, read off urdf/cassie.xml); no sensors (all added)
  static std::string mapText() {
    const model::LoadedModel lm = model::loadMjcf("urdf/cassie.xml");
    const mjModel* m = lm.model.get();
    std::ostringstream y;
    y << std::setprecision(17) << "format: cassie_irl_model_map_v1\nbodies:\n  pelvis: cassie-pelvis\n";
    for (int b = 2; b < m->nbody; ++b) {
      const std::string n = mj_id2name(m, mjOBJ_BODY, b);
      y << "  " << n << ": " << hyphenate(n) << "\n";
    }
    y << "joints:\n";
    for (int j = 1; j < m->njnt; ++j) {
      const std::string n = mj_id2name(m, mjOBJ_JOINT, j);
      y << "  " << n << ": " << hyphenate(n) << "\n";
    }
    y << "actuators:\n";
    for (int a = 0; a < m->nu; ++a) {
      const std::string n = mj_id2name(m, mjOBJ_ACTUATOR, a);
      y << "  " << n << ": " << hyphenate(n) << "\n";
    }
    y << "geoms:\n  left_foot_collision: left-foot-collision\n  right_foot_collision: right-foot-collision\n";
    y << "equalities:\n";
    for (int e = 0; e < m->neq; ++e) {
      const std::string n = mj_id2name(m, mjOBJ_EQUALITY, e);
      y << "  " << n << ": " << hyphenate(n) << "\n";
    }
    y << "sites:\n";
    for (const char* s : model::kSiteNames) {
      const int id = model::requireId(m, mjOBJ_SITE, s);
      const std::string body = hyphenate(mj_id2name(m, mjOBJ_BODY, m->site_bodyid[id]));
      const mjtNum* p = m->site_pos + 3 * id;
      const mjtNum* q = m->site_quat + 4 * id;
      y << "  " << s << ": {body: " << (body == "pelvis" ? "cassie-pelvis" : body) << ", pos: [" << p[0] << ", " << p[1]
        << ", " << p[2] << "], quat: [" << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3] << "]";
      if (m->site_type[id] == mjGEOM_BOX) {
        const mjtNum* z = m->site_size + 3 * id;
        y << ", type: box, size: [" << z[0] << ", " << z[1] << ", " << z[2] << "]";
      }
      y << "}\n";
    }
    return y.str();
  }

  // the simulation of the project's model and of the foreign copy through the adapter
  sim::SimConfig foreignConfig(const std::string& pelvis_pos = "0 0 1.0") {
    writeText(path("foreign.xml"), foreignText(pelvis_pos));
    writeText(path("map.yaml"), mapText());
    sim::SimConfig c = sim::loadSimConfig("config/sim.yaml");
    c.model_path = path("foreign.xml");
    c.model_map = path("map.yaml");
    return c;
  }

  fs::path dir_;
};

TEST_F(ModelAdapter, RenamedCopyOfTheProjectModelLoadsWithTheSameDynamics) {
  sim::SimConfig ours_config = sim::loadSimConfig("config/sim.yaml");
  ours_config.start_on_gantry = false;
  sim::SimConfig theirs_config = foreignConfig();
  theirs_config.start_on_gantry = false;
  ASSERT_NE(foreignText().find("left-hip-roll"), std::string::npos);
  ASSERT_EQ(foreignText().find("left_foot_touch"), std::string::npos);
  sim::CassieSim ours(ours_config);
  sim::CassieSim theirs(theirs_config);
  EXPECT_NE(theirs.modelFile().find(dir_.string()), std::string::npos) << "generated in the cache folder";
  EXPECT_EQ(ours.model()->nq, theirs.model()->nq);
  EXPECT_EQ(ours.model()->nv, theirs.model()->nv);
  EXPECT_EQ(ours.model()->nu, theirs.model()->nu);
  EXPECT_DOUBLE_EQ(mj_getTotalmass(ours.model()), mj_getTotalmass(theirs.model()));
  // 300 physics steps from the standing pose under the standing target, released
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(ours.stepControl(), sim::StepStatus::kOk);
    ASSERT_EQ(theirs.stepControl(), sim::StepStatus::kOk);
  }
  double worst = 0.0;
  for (int i = 0; i < ours.model()->nq; ++i)
    worst = std::max(worst, std::abs(ours.data()->qpos[i] - theirs.data()->qpos[i]));
  EXPECT_LT(worst, 1e-9);
  // the added sensors read what the project's do
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(ours.sensors().com_position[k], theirs.sensors().com_position[k], 1e-9);
    EXPECT_NEAR(ours.sensors().imu_gyro[k], theirs.sensors().imu_gyro[k], 1e-9);
  }
  EXPECT_NEAR(ours.sensors().foot_touch[0], theirs.sensors().foot_touch[0], 1e-6);
  // the same inputs give the same generated file (the cache is reused, not rewritten)
  const std::string again =
      model::adaptCassieModel(path("foreign.xml"), path("map.yaml"), {sim::resolvePackagePath("urdf/scene.xml"), ""});
  EXPECT_EQ(again, theirs.modelFile());
}

TEST_F(ModelAdapter, ABadNameMapNamesEveryProblem) {
  writeText(path("foreign.xml"), foreignText());
  std::string map = mapText();
  map = std::regex_replace(map, std::regex("left_knee: left-knee\n"), "left_knee: left-kne\n");
  map = std::regex_replace(map, std::regex("right_foot: right-foot\n"), "right_foot: right-fot\n");
  writeText(path("map.yaml"), map);
  try {
    model::adaptCassieModel(path("foreign.xml"), path("map.yaml"));
    FAIL() << "a map naming elements the model lacks must be refused";
  } catch (const ModelError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("left-kne'"), std::string::npos) << w;
    EXPECT_NE(w.find("right-fot'"), std::string::npos) << w;
    EXPECT_NE(w.find("map.yaml"), std::string::npos) << w;
  }
}

TEST_F(ModelAdapter, StrippedModelIsRefusedNamingAllMissingElementsAtOnce) {
  std::string x = readText("urdf/cassie.xml");
  for (const char* j : {"left_shin", "right_shin", "left_tarsus"}) {
    x = std::regex_replace(x, std::regex("<joint name=\"" + std::string(j) + "\"[^>]*/>"), "");
  }
  x = std::regex_replace(x, std::regex(R"(<subtreecom name="com_position"[^>]*/>)"), "");
  x = std::regex_replace(x, std::regex(R"(<touch name="left_foot_touch"[^>]*/>)"), "");
  writeText(path("stripped.xml"), x);
  const model::LoadedModel lm = model::loadMjcf(path("stripped.xml"));
  try {
    model::CassieIndex::resolve(lm.model.get(), false, path("stripped.xml"));
    FAIL() << "a stripped model must be refused";
  } catch (const ModelError& e) {
    const std::string w = e.what();
    for (const char* n : {"left_shin", "right_shin", "left_tarsus", "com_position", "left_foot_touch"}) {
      EXPECT_NE(w.find(n), std::string::npos) << n << " missing from: " << w;
    }
    EXPECT_NE(w.find("lacks 5 elements"), std::string::npos) << w;
    EXPECT_NE(w.find("stripped.xml"), std::string::npos) << w;
    EXPECT_NE(w.find("cassie_layout.h"), std::string::npos) << w;
    EXPECT_NE(w.find("cassie_index.cpp"), std::string::npos) << w;
    EXPECT_NE(w.find("model_map"), std::string::npos) << w;
  }
}

TEST_F(ModelAdapter, ReorderedBodyTreeGetsTheReferenceRemappedByJointName) {
  // urdf/cassie.xml with the right leg's subtree before the left leg's
  std::string x = readText("urdf/cassie.xml");
  const std::size_t left = x.find("      <body name=\"left_hip_roll_link\"");
  const std::size_t right = x.find("      <body name=\"right_hip_roll_link\"");
  const std::size_t end = x.find("    </body>\n  </worldbody>");
  ASSERT_TRUE(left != std::string::npos && right != std::string::npos && end != std::string::npos);
  const std::string swapped =
      x.substr(0, left) + x.substr(right, end - right) + x.substr(left, right - left) + x.substr(end);
  writeText(path("reordered.xml"), swapped);
  const model::LoadedModel lm = model::loadMjcf(path("reordered.xml"));
  const mjModel* m = lm.model.get();
  model::MjDataPtr d = model::makeData(m);

  const gait::ReferenceTrajectory shipped = gait::ReferenceTrajectory::load("config/gait/walk.traj");
  ASSERT_EQ(shipped.nq, m->nq) << "same sizes: only the names tell the layouts apart";
  auto loopGap = [&](const gait::ReferenceTrajectory& t) {
    double worst = 0.0;
    for (const gait::ReferenceSample& s : t.samples) {
      std::copy(s.qpos.data(), s.qpos.data() + m->nq, d->qpos);
      worst = std::max(worst, model::connectViolation(m, d.get()));
    }
    return worst;
  };
  EXPECT_GT(loopGap(shipped), 0.01) << "read in the wrong order the reference opens the loops";

  // the shipped (v2, no names) file: taken as made for urdf/cassie.xml and remapped
  gait::ReferenceTrajectory t = shipped;
  t.matchModel(m, path("reordered.xml"));
  EXPECT_LT(loopGap(t), 1e-4);
  const model::CassieIndex ix = model::CassieIndex::resolve(m, false);
  const model::LoadedModel ours = model::loadMjcf("urdf/cassie.xml");
  const model::CassieIndex ox = model::CassieIndex::resolve(ours.model.get(), false);
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    EXPECT_EQ(t.samples[3].qpos(ix.joint_qpos[j]), shipped.samples[3].qpos(ox.joint_qpos[j]));
    EXPECT_EQ(t.samples[3].qvel(ix.joint_dof[j]), shipped.samples[3].qvel(ox.joint_dof[j]));
  }

  // a v3 file names its joints: saved for the project's model, read back, remapped alike
  gait::ReferenceTrajectory v3 = shipped;
  v3.joints = gait::jointLayout(ours.model.get());
  v3.save(path("walk_v3.traj"));
  gait::ReferenceTrajectory back = gait::ReferenceTrajectory::load(path("walk_v3.traj"));
  EXPECT_EQ(back.joints, v3.joints);
  back.matchModel(m, path("reordered.xml"));
  EXPECT_LT(loopGap(back), 1e-4);
  EXPECT_EQ(back.joints, gait::jointLayout(m));

  // a joint without its namesake: refused, naming it
  writeText(path("renamed.xml"), std::regex_replace(swapped, std::regex("\"right_heel_spring\""), "\"right_heel\""));
  const model::LoadedModel other = model::loadMjcf(path("renamed.xml"));
  gait::ReferenceTrajectory r = shipped;
  try {
    r.matchModel(other.model.get(), path("renamed.xml"));
    FAIL() << "a joint that does not map must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("right_heel"), std::string::npos) << e.what();
  }
}

TEST_F(ModelAdapter, ImitationEnvOnTheReorderedModelStartsOnTheReference) {
  std::string x = readText("urdf/cassie.xml");
  const std::size_t left = x.find("      <body name=\"left_hip_roll_link\"");
  const std::size_t right = x.find("      <body name=\"right_hip_roll_link\"");
  const std::size_t end = x.find("    </body>\n  </worldbody>");
  writeText(path("cassie.xml"),
            x.substr(0, left) + x.substr(right, end - right) + x.substr(left, right - left) + x.substr(end));
  // the project's scene around it (the scene includes cassie.xml from its own folder)
  writeText(path("scene.xml"), readText("urdf/scene.xml"));
  env::ImitationEnvConfig ec = env::loadImitationEnvConfig("config/imitation.yaml");
  ec.sim.model_path = path("scene.xml");
  ec.random_phase = false;
  env::ImitationEnv e(ec);
  std::vector<double> obs(env::kObsDim);
  e.reset(obs.data());
  model::MjDataPtr d = model::makeData(e.sim().model());
  std::copy(e.sim().data()->qpos, e.sim().data()->qpos + e.sim().model()->nq, d->qpos);
  EXPECT_LT(model::connectViolation(e.sim().model(), d.get()), 1e-4)
      << "the episode starts on the remapped reference, loops closed";
  EXPECT_EQ(e.reference().joints, gait::jointLayout(e.sim().model()));
  // on the reference with no residual it walks its first steps as on the project's model
  env::ImitationEnvConfig oc = env::loadImitationEnvConfig("config/imitation.yaml");
  oc.random_phase = false;
  env::ImitationEnv ours(oc);
  std::vector<double> ours_obs(env::kObsDim);
  ours.reset(ours_obs.data());
  const env::Action zero{};
  for (int i = 0; i < 10; ++i) {
    const env::StepResult r = e.step(zero, obs.data());
    const env::StepResult o = ours.step(zero, ours_obs.data());
    ASSERT_FALSE(r.terminated) << "step " << i;
    EXPECT_NEAR(e.lastTerms().total, ours.lastTerms().total, 1e-6) << "step " << i;
    EXPECT_EQ(r.terminated, o.terminated);
  }
  for (int k = 0; k < env::kObsDim; ++k) EXPECT_NEAR(obs[k], ours_obs[k], 1e-6) << "observation " << k;
}

TEST_F(ModelAdapter, PelvisPlacedAtAnotherHeightHangsAtTheCommandedHeight) {
  sim::SimConfig ours_config = sim::loadSimConfig("config/sim.yaml");
  ours_config.gantry_lift = 0.05;
  sim::SimConfig theirs_config = foreignConfig("0 0 1.1");
  theirs_config.gantry_lift = 0.05;
  sim::CassieSim ours(ours_config);
  sim::CassieSim theirs(theirs_config);
  ASSERT_TRUE(theirs.onGantry());
  const double commanded = ours.sensors().pelvis_position[2];
  for (int i = 0; i < 33; ++i) {
    ASSERT_EQ(ours.stepControl(), sim::StepStatus::kOk);
    ASSERT_EQ(theirs.stepControl(), sim::StepStatus::kOk);
  }
  EXPECT_NEAR(theirs.sensors().pelvis_position[2], commanded, 2e-3);
  EXPECT_NEAR(theirs.sensors().pelvis_position[2], ours.sensors().pelvis_position[2], 1e-6);
}

TEST_F(ModelAdapter, MissingMeshOfAForeignModelNamesTheAsset) {
  std::string x = foreignText();
  x = std::regex_replace(x, std::regex(R"(<compiler angle="radian" autolimits="true"/>)"),
                         "<compiler angle=\"radian\" autolimits=\"true\" meshdir=\"assets\"/>\n"
                         "  <asset><mesh name=\"foot-mesh\" file=\"foot.obj\"/></asset>");
  x = std::regex_replace(x, std::regex(R"((<body name="left-foot-link"[^>]*>))"),
                         "$1\n<geom type=\"mesh\" mesh=\"foot-mesh\" contype=\"0\" conaffinity=\"0\" mass=\"0\"/>");
  fs::create_directories(dir_ / "robot");
  writeText(path("robot/cassie.xml"), x);
  writeText(path("map.yaml"), mapText());
  try {
    model::adaptCassieModel(path("robot/cassie.xml"), path("map.yaml"));
    FAIL() << "a missing mesh must be refused";
  } catch (const ModelError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("asset"), std::string::npos) << w;
    EXPECT_NE(w.find("foot-mesh"), std::string::npos) << w;
    EXPECT_NE(w.find((dir_ / "robot/assets/foot.obj").string()), std::string::npos) << w;
    EXPECT_EQ(w.find("the project's MJCF"), std::string::npos) << w;
  }
  // with the mesh in place, the generated file (in the cache, elsewhere) finds it by its absolute path
  fs::create_directories(dir_ / "robot/assets");
  writeText(path("robot/assets/foot.obj"),
            "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string file = model::adaptCassieModel(path("robot/cassie.xml"), path("map.yaml"));
  EXPECT_EQ(file.find(path("robot")), std::string::npos);
  EXPECT_NO_THROW(model::loadMjcf(file));
  // MuJoCo's own error about a model's missing asset says so too
  fs::remove(path("robot/assets/foot.obj"));
  try {
    model::loadMjcf(file);
    FAIL() << "the mesh is gone";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("asset of the model is missing"), std::string::npos) << e.what();
  }
}

TEST(ModelAdapterShippedMap, MenagerieMapNamesEverythingTheLoaderNeeds) {
  // Menagerie's model is not part of the project (the user passes its path), so the shipped map is
  // checked here for completeness: every element CassieIndex::resolve needs and Menagerie lacks
  // under the project's name is a key (sensors it lacks are added by the adapter)
  const YAML::Node map = YAML::LoadFile("config/models/menagerie_cassie_map.yaml");
  EXPECT_EQ(map["format"].as<std::string>(), "cassie_irl_model_map_v1");
  for (auto j : model::kJointNames) EXPECT_TRUE(map["joints"][std::string(j)]) << j;
  for (auto j : model::kClosedChainJoints) EXPECT_TRUE(map["joints"][j]) << j;
  for (auto a : model::kMotorNames) EXPECT_TRUE(map["actuators"][std::string(a)]) << a;
  EXPECT_TRUE(map["bodies"]["pelvis"]);
  for (auto b : model::kJointLinks) EXPECT_TRUE(map["bodies"][std::string(b)]) << b;
  for (auto s : model::kSiteNames) EXPECT_TRUE(map["sites"][s]) << s;
  for (auto g : model::kFootGeoms) EXPECT_TRUE(map["geoms"][g]) << g;
  for (auto e : model::kLoopConstraints) EXPECT_TRUE(map["equalities"][e]) << e;
}

}  // namespace
