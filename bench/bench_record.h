// A benchmark's figures as a file, so that the report (scripts/make_report.py) and anyone else can
// read them without parsing console text. Every bench takes `--out FILE.yaml`; without it nothing
// is written and the bench prints as before. The file records what a figure needs to be trusted:
// the command, the commit, the machine, the time, and the load average before and after (a bench
// that ran beside a training job says so).
//
//   bench_record_v1:
//     bench: bench_policy
//     command: "bench_policy --out docs/bench/bench_policy.yaml"
//     commit: 1a2b3c4   machine: "2 cores, 23 GiB, ..."   date: "2026-12-15T18:30:00Z"
//     load_before: 0.12  load_after: 1.05
//     figures: {float32_median_us: 4.1, ...}
//     units: {float32_median_us: us, ...}
//     notes: {...}
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"

namespace cassie_irl::bench {

class Record {
 public:
  // takes "--out FILE" (or --out=FILE) out of argv, so the bench's own parser never sees it
  Record(std::string name, int& argc, char** argv) : name_(std::move(name)), command_(commandLine(argc, argv)) {
    int w = 1;
    for (int r = 1; r < argc; ++r) {
      if (!std::strcmp(argv[r], "--out") && r + 1 < argc) {
        path_ = argv[++r];
      } else if (!std::strncmp(argv[r], "--out=", 6)) {
        path_ = argv[r] + 6;
      } else {
        argv[w++] = argv[r];
      }
    }
    argc = w;
    load_before_ = loadAverage();
    commit_ = gitCommit();  // at the start: the code the figures were measured with
  }

  // the output file, for a bench that takes it another way (a ROS parameter)
  void setPath(const std::string& path) { path_ = path; }

  void figure(const std::string& key, double value, const std::string& unit) {
    figures_.emplace_back(key, value);
    units_.emplace_back(key, unit);
  }
  void note(const std::string& key, const std::string& text) { notes_.emplace_back(key, text); }

  // writes the file when --out was given; a failure is printed (naming the path) and returns false
  bool write() const {
    if (path_.empty()) return true;
    YAML::Emitter y;
    y.SetDoublePrecision(6);
    y << YAML::BeginMap << YAML::Key << "bench_record_v1" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "bench" << YAML::Value << YAML::DoubleQuoted << name_;
    y << YAML::Key << "command" << YAML::Value << YAML::DoubleQuoted << command_;
    y << YAML::Key << "commit" << YAML::Value << YAML::DoubleQuoted << commit_;
    y << YAML::Key << "machine" << YAML::Value << YAML::DoubleQuoted << machineDescription();
    y << YAML::Key << "date" << YAML::Value << YAML::DoubleQuoted << utcTimestamp();
    y << YAML::Key << "load_before" << YAML::Value << load_before_;
    y << YAML::Key << "load_after" << YAML::Value << loadAverage();
    y << YAML::Key << "figures" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : figures_) y << YAML::Key << k << YAML::Value << v;
    y << YAML::EndMap << YAML::Key << "units" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, u] : units_) y << YAML::Key << k << YAML::Value << YAML::DoubleQuoted << u;
    y << YAML::EndMap;
    if (!notes_.empty()) {
      y << YAML::Key << "notes" << YAML::Value << YAML::BeginMap;
      for (const auto& [k, t] : notes_) y << YAML::Key << k << YAML::Value << YAML::DoubleQuoted << t;
      y << YAML::EndMap;
    }
    y << YAML::EndMap << YAML::EndMap;
    try {
      writeFileAtomic(path_, std::string(y.c_str()) + "\n");
    } catch (const std::exception& e) {
      std::cerr << name_ << ": could not write --out " << path_ << ": " << e.what() << "\n";
      return false;
    }
    std::cout << name_ << ": figures written to " << path_ << "\n";
    return true;
  }

 private:
  static double loadAverage() {
    double one = -1.0;
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
      if (std::fscanf(f, "%lf", &one) != 1) one = -1.0;
      std::fclose(f);
    }
    return one;
  }

  std::string name_, command_, commit_, path_;
  double load_before_ = -1.0;
  std::vector<std::pair<std::string, double>> figures_;
  std::vector<std::pair<std::string, std::string>> units_, notes_;
};

}  // namespace cassie_irl::bench
