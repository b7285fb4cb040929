#include "cassie_irl/common/provenance.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "cassie_irl/sim/sim_config.h"

extern char** environ;

namespace cassie_irl {
namespace {

// stdout of `git -C <root> args...`, run without a shell: the package root (CASSIE_IRL_ROOT or
// where the library lies) is one argument whatever characters it holds, never shell text
std::string runGit(const std::string& root, std::vector<std::string> args) {
  args.insert(args.begin(), {"git", "-C", root});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "git", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  std::string text;
  if (rc == 0) {
    char buf[256];
    for (ssize_t n; (n = read(out[0], buf, sizeof(buf))) != 0;) {
      if (n < 0) {
        if (errno == EINTR) continue;
        break;
      }
      text.append(buf, static_cast<std::size_t>(n));
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) text.clear();
  }
  close(out[0]);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

}  // namespace

std::string gitCommit() {
  const std::string root = sim::packageRoot();
  std::string commit = runGit(root, {"rev-parse", "--short", "HEAD"});
  if (commit.empty()) return "unknown";
  if (!runGit(root, {"status", "--porcelain", "--untracked-files=no"}).empty()) commit += "+dirty";
  return commit;
}

std::string commandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += std::string(i ? " " : "") + argv[i];
  return s;
}

}  // namespace cassie_irl

#include <fstream>
#include <thread>

namespace cassie_irl {

std::string utcTimestamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string blasDescription() {
  using CoreName = char* (*)();
  const auto core = reinterpret_cast<CoreName>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  const char* forced = std::getenv("OPENBLAS_CORETYPE");
  const std::string what = core ? std::string("OpenBLAS, ") + core() + " kernels" : "no OpenBLAS in this process";
  return what + " (OPENBLAS_CORETYPE" + (forced ? std::string("=") + forced : std::string(" unset")) + ")";
}

std::string machineDescription() {
  std::string model = "unknown CPU";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  long kb = 0;
  std::ifstream mem("/proc/meminfo");
  std::string key;
  mem >> key >> kb;
  return std::to_string(std::thread::hardware_concurrency()) + " cores, " + std::to_string(kb / (1024 * 1024)) +
         " GiB, " + model;
}

}  // namespace cassie_irl
