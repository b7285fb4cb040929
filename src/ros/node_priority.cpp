#include "cassie_irl/ros/node_priority.h"

#include <ros/console.h>

namespace cassie_irl::graph {

namespace {

bool report(bool ok, const std::string& node, const std::string& what, int priority, const std::string& why) {
  if (ok) {
    ROS_INFO_STREAM(node << ": " << what << " under SCHED_FIFO " << priority);
  } else {
    ROS_WARN_STREAM(node << ": SCHED_FIFO " << priority << " for " << what << " refused (" << why
                         << "): left at normal priority (give the user rtprio in /etc/security/limits.conf, "
                         << "or CAP_SYS_NICE)");
  }
  return ok;
}

}  // namespace

void readIoPriority(ParamReader& p, const std::string& key, int& value) {
  p.read(key, value);
  p.require(value >= 0 && value < kLoopPriority, key,
            "0 (normal scheduling) or a SCHED_FIFO priority 1-" + std::to_string(kLoopPriority - 1) +
                " (below the loop's " + std::to_string(kLoopPriority) + ")");
}

bool raiseProcessPriority(const std::string& node, const std::string& what, int priority) {
  if (priority <= 0) return false;
  std::string why;
  const bool ok = setProcessRealtimePriority(priority, &why);
  return report(ok, node, what, priority, why);
}

bool raiseThreadPriority(const std::string& node, const std::string& what, int priority) {
  if (priority <= 0) return false;
  std::string why;
  const bool ok = setRealtimePriority(priority, &why);
  return report(ok, node, what, priority, why);
}

}  // namespace cassie_irl::graph
