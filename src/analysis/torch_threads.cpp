// setTorchThreads (analysis/reward_analysis.h) in its own file: ATen/Parallel.h is a small part
// of LibTorch, so this compiles in seconds where a file with <torch/torch.h> takes ~30 s
#include <ATen/Parallel.h>

#include "cassie_irl/analysis/reward_analysis.h"

namespace cassie_irl::analysis {

void setTorchThreads(int n) {
  if (n > 0) at::set_num_threads(n);
}

}  // namespace cassie_irl::analysis
