// Checks a demonstration bag, prints what it holds, and optionally saves its transitions for
// train_ipmd:
//   read_demonstrations BAG [--trajectory FILE.traj] [--action-scale S] [--start-phase K] [--out FILE]
#include <iostream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/ros/demonstrations.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: read_demonstrations BAG [--trajectory FILE.traj] [--action-scale S] [--start-phase K] "
                 "[--out FILE]\n";
    return 1;
  }
  cassie_irl::graph::DemonstrationReaderConfig c;
  std::string out;
  try {
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw cassie_irl::ConfigError("option '" + a + "' needs a value");
        return argv[++i];
      };
      if (a == "--trajectory") c.trajectory = value();
      else if (a == "--action-scale") c.action_scale = std::stod(value());
      else if (a == "--start-phase") c.start_phase = std::stoi(value());
      else if (a == "--out") out = value();
      else throw cassie_irl::ConfigError("unknown option '" + a + "'");
    }
    cassie_irl::graph::DemonstrationStats s;
    const cassie_irl::rl::ReplayBuffer b = cassie_irl::graph::readDemonstrations(argv[1], c, &s);
    long terminal = 0;
    for (long i = 0; i < b.size(); ++i) terminal += b.terminated(i) > 0;
    std::cout << argv[1] << ": " << s.transitions << " transitions over " << s.episodes << " episodes ("
              << s.states << " states, " << s.targets << " PD targets; " << terminal << " end in a fall)\n";
    if (!out.empty()) {
      b.save(out);
      std::cout << "wrote " << out << " (for train_ipmd --demos)\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "read_demonstrations: " << e.what() << "\n";
    return 1;
  }
}
