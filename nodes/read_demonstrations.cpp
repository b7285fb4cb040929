// Checks a demonstration bag, prints what it holds, and optionally saves its transitions for
// train_ipmd:
//   read_demonstrations BAG [--trajectory FILE.traj] [--action-scale S] [--start-phase K] [--out FILE]
//
// `read_demonstrations --help` lists every option with its default.
// Exit status: 0 success, 1 usage or configuration error (bad option, missing or invalid bag or
// file).
#include <iostream>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/ros/demonstrations.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Checks a demonstration bag, prints what it holds, and optionally saves its transitions for "
      "train_ipmd (train_ipmd --demos FILE).",
      "read_demonstrations"};
  app.footer("Exit status: 0 success, 1 usage or configuration error.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  cassie_irl::graph::DemonstrationReaderConfig c;
  std::string bag, out;
  app.add_option("bag", bag, "a bag of the graph: cassie_irl/CassieState and cassie_irl/PDTarget")->required();
  app.add_option("--trajectory", c.trajectory, "the reference the expert tracked")->capture_default_str();
  app.add_option("--action-scale", c.action_scale, "rad per unit of policy output (the expert's)")
      ->capture_default_str();
  app.add_option("--start-phase", c.start_phase, "the reference sample episodes start on (sim_bridge reference_phase)")
      ->capture_default_str();
  app.add_option("--out", out, "file to save the transitions to, for train_ipmd --demos (default: none written)");
  if (const auto status = cassie_irl::parseCommandLine(app, argc, argv, "read_demonstrations")) return *status;
  try {
    cassie_irl::graph::DemonstrationStats s;
    const cassie_irl::rl::ReplayBuffer b = cassie_irl::graph::readDemonstrations(bag, c, &s);
    long terminal = 0;
    for (long i = 0; i < b.size(); ++i) terminal += b.terminated(i) > 0;
    std::cout << bag << ": " << s.transitions << " transitions over " << s.episodes << " episodes (" << s.states
              << " states, " << s.targets << " PD targets; " << terminal << " end in a fall)\n";
    if (!out.empty()) {
      b.save(out);
      std::cout << "wrote " << out << " (for train_ipmd --demos)\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[read_demonstrations] error: " << e.what() << "\n";
    return 1;
  }
}
