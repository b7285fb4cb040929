// The generation folder the checkpoint_manifest harness verifies against, shared with the seed
// generator (make_seeds), which writes its real MANIFEST.yaml with CheckpointStore::write.
#pragma once

#include <fstream>
#include <string>

namespace cassie_irl::fuzz {

constexpr long kCheckpointStep = 12000;

// the files of one generation, as a learner writes them (contents small and fixed)
inline void writeCheckpointFiles(const std::string& dir) {
  std::ofstream(dir + "/checkpoint.pt", std::ios::binary) << std::string("PK\x03\x04 torch archive stand-in", 28);
  std::ofstream(dir + "/replay.bin", std::ios::binary) << std::string("replay buffer stand-in\n");
  std::ofstream(dir + "/learner_state.yaml") << "step: 12000\nepisodes: 31\n";
}

}  // namespace cassie_irl::fuzz
