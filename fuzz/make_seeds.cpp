// Writes the seeds that are binary or made by the project's own writers: replay files
// (ReplayBuffer::save) and a checkpoint generation's MANIFEST.yaml (CheckpointStore::write).
//   make_seeds CORPUS_ROOT      (fuzz/corpus; scripts/fuzz.sh runs it when a seed is missing)
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "cassie_irl/common/checkpoint_store.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/replay_buffer.h"
#include "checkpoint_fixture.h"

using namespace cassie_irl;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds CORPUS_ROOT\n");
    return 2;
  }
  const fs::path root = argv[1];
  fs::create_directories(root / "replay_file");
  // a full buffer of the imitation MDP's sizes and a small partly filled one of other sizes
  {
    rl::ReplayBuffer b(2, env::kObsDim, env::kActDim);
    std::vector<double> obs(env::kObsDim), act(env::kActDim), next(env::kObsDim);
    for (int t = 0; t < 3; ++t) {
      for (int i = 0; i < env::kObsDim; ++i) obs[i] = 0.01 * (i + t), next[i] = 0.01 * (i + t + 1);
      for (int i = 0; i < env::kActDim; ++i) act[i] = 0.1 * i - 0.5;
      b.add(obs.data(), act.data(), 0.5 * t, next.data(), t == 2);
    }
    b.save((root / "replay_file" / "imitation_2.bin").string());
  }
  {
    rl::ReplayBuffer b(4, 3, 1);
    const double obs[3] = {1, 2, 3}, act[1] = {-1}, next[3] = {2, 3, 4};
    b.add(obs, act, 1.0, next, false);
    b.save((root / "replay_file" / "small_3x1.bin").string());
  }
  // a generation as the learner writes it; its manifest is the seed
  {
    const fs::path run = fs::temp_directory_path() / ("cassie_irl_make_seeds_" + std::to_string(::getpid()));
    CheckpointStore store(run.string());
    const auto g = store.write(fuzz::kCheckpointStep, [](const std::string& dir) { fuzz::writeCheckpointFiles(dir); });
    fs::create_directories(root / "checkpoint_manifest");
    fs::copy_file(g.dir + "/MANIFEST.yaml", root / "checkpoint_manifest" / "MANIFEST.yaml",
                  fs::copy_options::overwrite_existing);
    fs::remove_all(run);
  }
  std::printf("make_seeds: wrote the replay and checkpoint seeds under %s\n", root.string().c_str());
  return 0;
}
