#include "cassie_irl/common/realtime.h"

#include <dirent.h>
#include <pthread.h>
#include <sched.h>
#include <sys/types.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace cassie_irl {
namespace {

bool validPriority(int priority, std::string* error) {
  if (priority >= sched_get_priority_min(SCHED_FIFO) && priority <= sched_get_priority_max(SCHED_FIFO)) return true;
  if (error) *error = "SCHED_FIFO priority " + std::to_string(priority) + " is outside 1-99";
  return false;
}

}  // namespace

std::vector<pid_t> threadsOfThisProcess() {
  std::vector<pid_t> tids;
  DIR* dir = opendir("/proc/self/task");
  if (!dir) return tids;
  while (const dirent* e = readdir(dir)) {
    const long tid = std::strtol(e->d_name, nullptr, 10);
    if (tid > 0) tids.push_back(static_cast<pid_t>(tid));
  }
  closedir(dir);
  return tids;
}

bool setRealtimePriority(int priority, std::string* error) {
  if (!validPriority(priority, error)) return false;
  sched_param sp{};
  sp.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (rc != 0 && error) *error = std::strerror(rc);
  return rc == 0;
}

bool setProcessRealtimePriority(int priority, std::string* error) {
  if (!validPriority(priority, error)) return false;
  const std::vector<pid_t> tids = threadsOfThisProcess();
  if (tids.empty()) {
    if (error) *error = "cannot list /proc/self/task";
    return false;
  }
  sched_param sp{};
  sp.sched_priority = priority;
  for (const pid_t tid : tids) {
    if (sched_setscheduler(tid, SCHED_FIFO, &sp) == 0 || errno == ESRCH) continue;  // ESRCH: ended meanwhile
    if (error) *error = std::strerror(errno);
    return false;
  }
  return true;
}

bool allThreadsFifo() {
  const std::vector<pid_t> tids = threadsOfThisProcess();
  for (const pid_t tid : tids) {
    const int policy = sched_getscheduler(tid);
    if (policy >= 0 && policy != SCHED_FIFO) return false;
  }
  return !tids.empty();
}

}  // namespace cassie_irl
