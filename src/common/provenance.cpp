#include "cassie_irl/common/provenance.h"

#include <cstdio>

#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl {
namespace {

std::string run(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof(buf), p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string gitCommit() {
  const std::string git = "git -C '" + sim::packageRoot() + "' ";
  std::string commit = run(git + "rev-parse --short HEAD 2>/dev/null");
  if (commit.empty()) return "unknown";
  if (!run(git + "status --porcelain --untracked-files=no 2>/dev/null").empty()) commit += "+dirty";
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
