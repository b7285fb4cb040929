#include "cassie_irl/ros/groups_source.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/master.h>

#include <algorithm>
#include <set>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::graph {

std::vector<std::string> discoverGroups() {
  ::ros::master::V_TopicInfo topics;
  std::vector<std::string> found;
  if (!::ros::master::getTopics(topics)) return found;
  const std::string tail = "/state";
  for (const auto& t : topics) {
    if (t.datatype != "cassie_irl/CassieState" || t.name.size() <= tail.size() ||
        t.name.compare(t.name.size() - tail.size(), tail.size(), tail) != 0) {
      continue;
    }
    found.push_back(t.name.substr(0, t.name.size() - tail.size()));
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

GroupsSource::GroupsSource(::ros::NodeHandle nh, const GroupsSourceConfig& config) : config_(config) {
  if (config.namespaces.empty()) {
    throw ConfigError(
        "actor groups: no namespace given; list the groups' namespaces (e.g. groups: [/g0, /g1]) "
        "or set groups: auto with their sim_bridges running");
  }
  std::set<std::string> seen;
  for (const std::string& ns : config.namespaces) {
    if (ns.empty() || !seen.insert(ns).second) {
      throw ConfigError("actor groups: the namespace '" + ns + "' is " + (ns.empty() ? "empty" : "listed twice") +
                        "; give each group its own namespace");
    }
  }
  if (!(config.drop_after > 0.0)) throw ConfigError("actor groups: drop_after must be > 0 s");
  for (const std::string& ns : config.namespaces) {
    GraphSourceConfig gc = config.graph;
    gc.ns = ns;
    groups_.push_back(std::make_unique<GraphSource>(nh, gc));
    GroupStatus st;
    st.ns = ns;
    status_.push_back(st);
  }
  const std::size_t n = groups_.size();
  obs_.assign(n * env::kObsDim, 0.0);
  final_obs_.assign(n * env::kObsDim, 0.0);
  rewards_.assign(n, 0.0);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  valid_.assign(n, 0);
  taken_.assign(n * env::kActDim, 0.0);
  diagnostics_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
}

void GroupsSource::copyOut(std::size_t g, bool with_step) {
  const GraphSource& s = *groups_[g];
  std::copy(s.obs().begin(), s.obs().end(), obs_.begin() + static_cast<std::ptrdiff_t>(g * env::kObsDim));
  if (!with_step) return;
  std::copy(s.finalObs().begin(), s.finalObs().end(),
            final_obs_.begin() + static_cast<std::ptrdiff_t>(g * env::kObsDim));
  rewards_[g] = s.rewards()[0];
  terminated_[g] = s.terminated()[0];
  truncated_[g] = s.truncated()[0];
  if (const std::vector<double>* taken = s.actionsTaken()) {
    std::copy(taken->begin(), taken->end(), taken_.begin() + static_cast<std::ptrdiff_t>(g * env::kActDim));
  }
}

void GroupsSource::drop(std::size_t g, const std::string& why) {
  status_[g].active = false;
  ++status_[g].drops;
  groups_[g]->forget();
  ROS_WARN_STREAM(config_.node << ": actor group " << status_[g].ns << " dropped (" << why
                               << "); the others go on, and it rejoins when its sim_bridge steps again");
  publishDiagnostics(true);
}

void GroupsSource::tryRejoin(std::size_t g) {
  try {
    if (!groups_[g]->rejoin()) return;
  } catch (const std::exception& e) {
    groups_[g]->forget();
    ROS_WARN_STREAM_THROTTLE(5.0, config_.node << ": actor group " << status_[g].ns << " not back yet: " << e.what());
    return;
  }
  status_[g].active = true;
  ++status_[g].rejoins;
  copyOut(g, false);
  ROS_WARN_STREAM(config_.node << ": actor group " << status_[g].ns << " rejoined (rejoin " << status_[g].rejoins
                               << ")");
  publishDiagnostics(true);
}

void GroupsSource::reset() {
  // every group's first state, within one deadline for all; the states already waiting are kept
  // (a lockstep bridge publishes its state once and waits for the answer)
  const ::ros::WallTime until = ::ros::WallTime::now() + ::ros::WallDuration(config_.graph.state_timeout);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    while (!groups_[g]->stateWaiting() && ::ros::WallTime::now() < until && ::ros::ok()) {
      ::ros::WallDuration(0.01).sleep();
    }
    groups_[g]->setStateTimeout(config_.drop_after);
    std::string why = "no state within " + std::to_string(config_.graph.state_timeout) + " s";
    try {
      status_[g].active = groups_[g]->rejoin();
    } catch (const SimulationError& e) {
      status_[g].active = false;
      why = e.what();
    }
    if (status_[g].active) {
      copyOut(g, false);
    } else {
      groups_[g]->forget();
      ROS_WARN_STREAM(config_.node << ": actor group " << status_[g].ns << " is not up (" << why
                                   << "); it joins when its sim_bridge starts");
    }
  }
  if (std::none_of(status_.begin(), status_.end(), [](const GroupStatus& s) { return s.active; })) {
    std::string list;
    for (const auto& s : status_) list += (list.empty() ? "" : ", ") + s.ns;
    throw SimulationError("actor groups: no sim_bridge answered in any of " + list +
                          "; start the groups (launch/actor_group.launch) or check the namespaces");
  }
  publishDiagnostics(true);
}

void GroupsSource::step(const std::vector<double>& actions) {
  const std::size_t n = groups_.size();
  if (actions.size() != n * env::kActDim) {
    throw InvalidArgument("actor groups: " + std::to_string(actions.size()) + " action values for " +
                          std::to_string(n) + " groups of " + std::to_string(env::kActDim));
  }
  std::vector<char> sent(n, 0);
  for (std::size_t g = 0; g < n; ++g) {
    valid_[g] = 0;
    if (!status_[g].active) continue;
    groups_[g]->send(actions.data() + g * env::kActDim);  // every bridge steps at once
    sent[g] = 1;
  }
  for (std::size_t g = 0; g < n; ++g) {
    if (!sent[g]) continue;
    try {
      groups_[g]->receive();
    } catch (const SimulationError& e) {
      drop(g, e.what());
      continue;
    }
    copyOut(g, true);
    if (!groups_[g]->lastValid()) {  // local acting: the policy did not answer that state
      ++status_[g].unanswered;
      continue;
    }
    valid_[g] = 1;
    ++status_[g].transitions;
  }
  // the dropped groups whose bridges step again rejoin; true when any group is up
  auto rejoinWaiting = [&] {
    bool any = false;
    for (std::size_t g = 0; g < n; ++g) {
      if (!status_[g].active && groups_[g]->stateWaiting()) tryRejoin(g);
      any = any || status_[g].active;
    }
    return any;
  };
  // nobody up: wait a little for a group to come back, then let the learner look at its stop flag
  for (int k = 0; !rejoinWaiting() && k < 10; ++k) ::ros::WallDuration(0.1).sleep();
  publishDiagnostics(false);
}

void GroupsSource::publishDiagnostics(bool force) {
  const ::ros::WallTime now = ::ros::WallTime::now();
  if (!force && (now - last_diagnostics_).toSec() < 1.0) return;
  last_diagnostics_ = now;
  diagnostic_msgs::DiagnosticArray msg;
  msg.header.stamp = ::ros::Time::now();
  for (const GroupStatus& s : status_) {
    diagnostic_msgs::DiagnosticStatus d;
    d.name = config_.node + ": actor group " + s.ns;
    d.hardware_id = s.ns;
    d.level = s.active ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::WARN;
    d.message = s.active ? "stepping" : "dropped: no state within drop_after";
    auto kv = [&](const std::string& k, const std::string& v) {
      diagnostic_msgs::KeyValue x;
      x.key = k;
      x.value = v;
      d.values.push_back(x);
    };
    kv("transitions", std::to_string(s.transitions));
    kv("drops", std::to_string(s.drops));
    kv("rejoins", std::to_string(s.rejoins));
    if (config_.graph.local_acting) kv("unanswered", std::to_string(s.unanswered));
    msg.status.push_back(d);
  }
  diagnostics_.publish(msg);
}

}  // namespace cassie_irl::graph
