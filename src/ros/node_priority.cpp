#include "cassie_irl/ros/node_priority.h"

#include <ros/console.h>

#include "cassie_irl/common/realtime.h"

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
