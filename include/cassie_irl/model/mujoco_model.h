// RAII ownership of MuJoCo models and data, and loading with errors that name the fix.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace cassie_irl::model {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// a loaded model and what the compiler said about it
struct LoadedModel {
  MjModelPtr model;
  std::string compiler_warning;  // empty when MuJoCo reported none
};

// loads an MJCF file; throws ModelError naming the file and MuJoCo's message when it is missing
// or malformed
LoadedModel loadMjcf(const std::string& path);

// loads an MJCF document from a string (tests and tools); throws ModelError on failure
LoadedModel loadMjcfString(const std::string& xml);

MjModelPtr copyModel(const mjModel* m);
MjDataPtr makeData(const mjModel* m);

// the names of the MuJoCo warnings raised on d so far ("" when none)
std::string describeWarnings(const mjData* d);
bool hasWarnings(const mjData* d);

// id of a named object; throws ModelError naming the object and the file's expected layout
int requireId(const mjModel* m, mjtObj type, const std::string& name);

}  // namespace cassie_irl::model
