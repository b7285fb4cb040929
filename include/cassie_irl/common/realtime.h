// Realtime scheduling for the robot-side processes (sim_bridge's PD loop, the UDP driver, the
// policy node): SCHED_FIFO, as on a robot's computer, so that a training job or a build on the same
// machine cannot delay a state or its answer. Both need CAP_SYS_NICE or an rtprio limit; when the
// system refuses they return false with the reason and change nothing.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace cassie_irl {

// the SCHED_FIFO priority of a robot's 2 kHz loop (sim_bridge's, the UDP driver's, cassie_udp_sim's);
// a node's other threads (its PD-target intake) go below it
constexpr int kLoopPriority = 80;

// the calling thread under SCHED_FIFO at this priority (1-99)
bool setRealtimePriority(int priority, std::string* error);

// every thread of this process under SCHED_FIFO at this priority (1-99): roscpp's receive, spinner
// and timer threads included, and threads started later, which inherit it. On a refusal part way
// (a thread that ended meanwhile is skipped) the threads already changed keep the priority.
bool setProcessRealtimePriority(int priority, std::string* error);

// the scheduling policy of every thread of this process is SCHED_FIFO (for tests and diagnostics)
bool allThreadsFifo();

// the thread ids of this process (/proc/self/task); empty when it cannot be read
std::vector<pid_t> threadsOfThisProcess();

}  // namespace cassie_irl
