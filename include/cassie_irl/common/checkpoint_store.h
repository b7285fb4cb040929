// A run folder's checkpoints as whole generations, so that a kill, a full disk or a corrupted file
// never leaves a checkpoint whose parts disagree:
//
//   OUT/checkpoints/000000012000/   one generation: every file of the checkpoint at step 12000
//       checkpoint.pt replay.bin learner_state.yaml ...
//       MANIFEST.yaml                written last: the step, each file's size and CRC-32
//
// A generation is written into a hidden folder beside the others, checked, synced and renamed into
// place in one step; the newest `keep` generations stay. On resume the newest generation whose
// manifest verifies is used; each newer one that does not is reported and skipped (the previous
// generation is the fallback).
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace cassie_irl {

class CheckpointStore {
 public:
  explicit CheckpointStore(std::string run_dir, int keep = 2);

  struct Generation {
    long step = 0;
    std::string dir;  // the generation's folder
  };

  // writes one generation: `write(dir)` puts its files into dir (a temporary folder), then the
  // manifest is written and the folder renamed into place. Throws IoError (the previous
  // generations kept) when anything fails.
  Generation write(long step, const std::function<void(const std::string& dir)>& write_files);

  // every generation folder on disk, newest first (complete or not)
  std::vector<Generation> generations() const;

  // "" when the generation's manifest verifies (every file there, of its size and CRC-32), else
  // what is wrong with it
  static std::string verify(const Generation& g);

  // the newest generation that verifies and that `accept` (a loader: it throws or returns an error
  // text) takes; each one skipped is reported to log with the reason. nullopt when none.
  std::optional<Generation> loadNewest(const std::function<std::string(const Generation&)>& accept, std::ostream* log,
                                       std::vector<std::string>* reasons = nullptr) const;

  const std::string& dir() const { return root_; }

 private:
  std::string run_dir_, root_;
  int keep_;
};

}  // namespace cassie_irl
