// The replay / transition file (rl/replay_buffer.h, replay.bin and read_demonstrations --out):
// ReplayBuffer::fromFile (the file's own capacity and sizes) and load into a buffer of the
// imitation MDP's sizes. An accepted buffer's rows are read once.
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/replay_buffer.h"
#include "fuzz_common.h"

using namespace cassie_irl;

namespace {
float touch(const rl::ReplayBuffer& b) {
  float sum = 0;
  for (long i = 0; i < b.size(); ++i) {
    sum += b.obs(i)[b.obsDim() - 1] + b.action(i)[b.actDim() - 1] + b.nextObs(i)[0] + b.reward(i) + b.terminated(i);
  }
  return sum;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("replay.bin");
  file.write(data, size);
  fuzz::expectDocumentedErrors("replay_file fromFile", [&] {
    const rl::ReplayBuffer b = rl::ReplayBuffer::fromFile(file.path());
    if (b.size() < 0 || b.size() > b.capacity() || b.obsDim() < 1 || b.actDim() < 1)
      fuzz::finding("replay_file", "a buffer of impossible sizes accepted");
    (void)touch(b);
  });
  fuzz::expectDocumentedErrors("replay_file load", [&] {
    static rl::ReplayBuffer b(64, env::kObsDim, env::kActDim);
    b.load(file.path());
    if (b.size() < 0 || b.size() > b.capacity()) fuzz::finding("replay_file", "load left an impossible size");
    (void)touch(b);
  });
  return 0;
}
