#include "cassie_irl/ros/trainer_node.h"

#include <cassie_irl/NetworkWeights.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <sstream>

#include "cassie_irl/common/files.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::graph {

namespace {
std::atomic<bool> interrupted{false};
}  // namespace

void readTrainerParams(ParamReader& p, TrainerParams& t) {
  p.read("config", t.config);
  p.read("out_dir", t.out_dir);
  p.read("steps", t.steps);
  p.read("resume", t.resume);
  p.read("restart", t.restart);
  p.require(t.steps >= 0, "steps", ">= 0 (0 keeps the config's learner.total_steps)");
  p.require(!t.config.empty(), "config", "a training file (config/sac_imitation.yaml, config/ipmd_cassie.yaml)");
}

void applyTrainerParams(const TrainerParams& t, rl::LearnerConfig& lc, const std::string& default_out) {
  if (!t.out_dir.empty()) lc.out_dir = t.out_dir;
  if (lc.out_dir.empty()) lc.out_dir = default_out;
  lc.out_dir = sim::resolvePath(lc.out_dir);
  if (t.steps > 0) lc.total_steps = t.steps;
  lc.resume = t.resume;
  lc.restart = t.restart;
  lc.stop_requested = trainerStopRequested;
}

void readActing(ParamReader& p, GraphSourceConfig& gc) {
  std::string acting = "central";
  p.read("acting", acting);
  p.require(acting == "central" || acting == "local", "acting",
            "central (the learner acts for the groups) | local (each group's policy node acts)");
  gc.local_acting = acting == "local";
}

std::unique_ptr<rl::SampleSource> makeGraphSource(ros::NodeHandle& nh, ParamReader& p, const GraphSourceConfig& gc,
                                                  const std::string& node) {
  std::string groups, bridge_ns = gc.ns;
  double discover_wait = 30.0, drop_after = 5.0;
  int min_groups = 1;
  p.read("bridge_ns", bridge_ns);
  p.read("groups", groups);
  p.read("discover_wait", discover_wait);
  p.read("min_groups", min_groups);
  p.read("drop_after", drop_after);
  p.require(drop_after > 0.0, "drop_after", "> 0 s");
  p.require(min_groups >= 1, "min_groups", ">= 1");
  if (groups.empty()) {
    GraphSourceConfig one = gc;
    one.ns = bridge_ns;
    return std::make_unique<GraphSource>(nh, one);
  }
  GroupsSourceConfig c;
  c.graph = gc;
  c.drop_after = drop_after;
  c.node = node;
  c.namespaces.clear();
  if (groups == "auto") {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(discover_wait);
    while (ros::ok()) {
      c.namespaces = discoverGroups();
      if (static_cast<int>(c.namespaces.size()) >= min_groups || ros::WallTime::now() > until) break;
      ros::WallDuration(0.5).sleep();
    }
    p.require(!c.namespaces.empty(), "groups",
              "a list of namespaces: auto found no cassie_irl/CassieState '<ns>/state' topic within discover_wait");
  } else {
    std::string token;
    for (char ch : groups + ",") {
      if (ch == ',' || ch == ' ' || ch == '\t') {
        if (!token.empty()) c.namespaces.push_back(token);
        token.clear();
      } else {
        token += ch;
      }
    }
  }
  std::string list;
  for (const auto& ns : c.namespaces) list += (list.empty() ? "" : ", ") + ns;
  ROS_INFO_STREAM(node << ": " << c.namespaces.size() << " actor group(s): " << list);
  return std::make_unique<GroupsSource>(nh, c);
}

bool trainerStopRequested() { return interrupted.load() || !ros::ok(); }

int runTrainerNode(int argc, char** argv, const std::string& name,
                   const std::function<void(ros::NodeHandle& nh, ros::NodeHandle& pnh)>& body) {
  ros::init(argc, argv, name, ros::init_options::NoSigintHandler);
  std::signal(SIGINT, [](int) { interrupted = true; });
  std::signal(SIGTERM, [](int) { interrupted = true; });  // roslaunch's escalation: still a checkpoint
  reportFileSizeLimitAsError();
  ros::NodeHandle nh, pnh("~");
  try {
    body(nh, pnh);
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM(name << ": " << e.what());
    return 1;
  }
}

WeightsPublisher::WeightsPublisher(ros::NodeHandle& nh, const std::string& topic, std::string kind, std::string node)
    : pub_(nh.advertise<NetworkWeights>(topic, 1, /*latch=*/true)),
      topic_(topic),
      kind_(std::move(kind)),
      node_(std::move(node)) {}

bool WeightsPublisher::publish(std::uint32_t version, std::uint64_t trained_steps, const std::string& file) {
  std::ifstream f(file);
  std::stringstream text;
  text << f.rdbuf();
  if (!f.is_open() || text.str().empty()) {
    ROS_ERROR_STREAM(node_ << ": cannot read the exported " << kind_ << " '" << file << "'; version " << version
                           << " is not published on " << topic_ << " (training goes on)");
    return false;
  }
  NetworkWeights w;
  createNetworkWeightsMsg(kind_, version, trained_steps, text.str(), ros::Time::now(), w);
  pub_.publish(w);
  ROS_INFO_STREAM(node_ << ": published " << kind_ << " version " << version << " at " << trained_steps
                        << " samples on " << topic_);
  return true;
}

}  // namespace cassie_irl::graph
