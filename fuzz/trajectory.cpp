// The reference trajectory file (gait/reference_trajectory.h, text v2): load; an accepted
// trajectory is saved and loaded again (what make_gait writes must read back).
#include <cmath>

#include "cassie_irl/gait/reference_trajectory.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("walk.traj"), again("again.traj");
  fuzz::expectDocumentedErrors("trajectory", [&] {
    const gait::ReferenceTrajectory t = gait::ReferenceTrajectory::load(file.write(data, size));
    if (t.size() < 1 || !(t.control_dt > 0) || !std::isfinite(t.period()))
      fuzz::finding("trajectory", "a trajectory without samples or with a bad control_dt accepted");
    for (const auto& s : t.samples) {
      if (s.qpos.size() != t.nq || s.qvel.size() != t.nv)
        fuzz::finding("trajectory", "a sample of the wrong size accepted");
    }
    t.save(again.path());
    const gait::ReferenceTrajectory back = gait::ReferenceTrajectory::load(again.path());
    if (back.size() != t.size()) fuzz::finding("trajectory", "save then load changed the sample count");
  });
  return 0;
}
