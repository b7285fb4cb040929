// SCHED_FIFO for a node's threads with its outcome in the node's log: the one place the policy
// node, sim_bridge and the UDP driver turn their priority parameters into scheduling
// (common/realtime.h does the scheduling, ROS-free).
#pragma once

#include <string>

#include "cassie_irl/common/realtime.h"  // kLoopPriority
#include "cassie_irl/ros/params.h"

namespace cassie_irl::graph {

// reads a node's io priority (its threads besides the loop) from key into value: 0 (normal
// scheduling) or a SCHED_FIFO priority below the loop's kLoopPriority; a ConfigError otherwise
void readIoPriority(ParamReader& p, const std::string& key, int& value);

// what names the threads in the log ("every thread", "the node's threads", "the PD loop"). When
// the system refuses (no CAP_SYS_NICE or rtprio) the refusal is warned with its reason and the fix,
// and the threads keep normal scheduling; never throws.
// every thread of this process (roscpp's included, later ones inherit it); priority 0: nothing
bool raiseProcessPriority(const std::string& node, const std::string& what, int priority);
// the calling thread (a robot's loop); priority 0: nothing
bool raiseThreadPriority(const std::string& node, const std::string& what, int priority);

}  // namespace cassie_irl::graph
