// Checks a demonstration bag and prints what it holds:
//   read_demonstrations BAG [trajectory.traj] [action_scale]
#include <iostream>

#include "cassie_irl/ros/demonstrations.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: read_demonstrations BAG [trajectory.traj] [action_scale]\n";
    return 1;
  }
  cassie_irl::graph::DemonstrationReaderConfig c;
  if (argc > 2) c.trajectory = argv[2];
  if (argc > 3) c.action_scale = std::stod(argv[3]);
  try {
    cassie_irl::graph::DemonstrationStats s;
    const cassie_irl::rl::ReplayBuffer b = cassie_irl::graph::readDemonstrations(argv[1], c, &s);
    long terminal = 0;
    for (long i = 0; i < b.size(); ++i) terminal += b.terminated(i) > 0;
    std::cout << argv[1] << ": " << s.transitions << " transitions over " << s.episodes << " episodes ("
              << s.states << " states, " << s.targets << " PD targets; " << terminal << " end in a fall)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "read_demonstrations: " << e.what() << "\n";
    return 1;
  }
}
