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
