// common/realtime.h: SCHED_FIFO for a robot-side process's every thread (the policy node's
// ~realtime_priority, sim_bridge's realtime/io_priority).
#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "cassie_irl/common/realtime.h"

namespace {

// every thread of this process back to normal scheduling (the rest of the suite runs as before)
void allThreadsNormal() {
  const std::vector<pid_t> tids = cassie_irl::threadsOfThisProcess();
  ASSERT_FALSE(tids.empty()) << "cannot list /proc/self/task";
  sched_param sp{};
  for (const pid_t tid : tids) sched_setscheduler(tid, SCHED_OTHER, &sp);
}

}  // namespace

TEST(Realtime, EveryThreadOfTheProcessAndLaterOnesRunUnderFifoOrNothingChanges) {
  std::atomic<bool> stop{false};
  std::thread earlier([&] {  // a thread started before the call (roscpp's receive thread, say)
    while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  std::string why;
  const bool granted = cassie_irl::setProcessRealtimePriority(10, &why);
  if (granted) {
    EXPECT_TRUE(cassie_irl::allThreadsFifo());
    int later_policy = -1;
    std::thread later([&] { later_policy = sched_getscheduler(0); });  // inherits the creator's
    later.join();
    EXPECT_EQ(later_policy, SCHED_FIFO);
  } else {
    // an unprivileged machine (no CAP_SYS_NICE, no rtprio limit): refused by name, nothing changed
    std::cout << "[realtime] SCHED_FIFO refused here: " << why << "\n";
    EXPECT_FALSE(why.empty());
    EXPECT_FALSE(cassie_irl::allThreadsFifo());
  }
  stop = true;
  earlier.join();
  allThreadsNormal();
  EXPECT_FALSE(cassie_irl::allThreadsFifo());
}

TEST(Realtime, APriorityOutsideFifosRangeIsRefusedByName) {
  for (const int p : {0, 100, -3}) {
    std::string why;
    EXPECT_FALSE(cassie_irl::setProcessRealtimePriority(p, &why));
    EXPECT_NE(why.find("outside 1-99"), std::string::npos) << why;
    why.clear();
    EXPECT_FALSE(cassie_irl::setRealtimePriority(p, &why));
    EXPECT_NE(why.find("outside 1-99"), std::string::npos) << why;
  }
  EXPECT_FALSE(cassie_irl::allThreadsFifo());
}
