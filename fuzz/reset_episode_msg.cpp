// The reset_episode request (ros/conversions.h readResetEpisodeRequest): random terrain names,
// seeds, placements (NaN, Inf, huge) and gantry values, on a map of random half extents. An
// accepted request lies on the map with a finite yaw within 2 pi.
#include <cmath>

#include "cassie_irl/ros/conversions.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  ResetEpisode::Request req;
  static const char* kTerrains[] = {"", "flat", "random", "gradual", "gravel", "sine", "mixed"};
  req.terrain = in.ConsumeBool() ? std::string(in.PickValueInArray(kTerrains)) : in.ConsumeRandomLengthString(32);
  req.seed = in.ConsumeIntegral<std::int64_t>();
  req.x = fuzz::awkwardDouble(in);
  req.y = fuzz::awkwardDouble(in);
  req.yaw = fuzz::awkwardDouble(in);
  req.gantry = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint8_t>(0, 2) : in.ConsumeIntegral<std::uint8_t>();
  const double half_x = in.ConsumeBool() ? 30.0 : std::abs(fuzz::awkwardDouble(in));
  const double half_y = in.ConsumeBool() ? 4.0 : std::abs(fuzz::awkwardDouble(in));
  fuzz::expectDocumentedErrors("reset_episode_msg", [&] {
    sim::ResetOptions o;
    std::string error;
    if (!graph::readResetEpisodeRequest(req, half_x, half_y, o, &error)) {
      if (error.empty()) fuzz::finding("reset_episode_msg", "refused without a reason");
      return;
    }
    if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.yaw) || std::abs(o.yaw) > 2 * M_PI ||
        std::abs(o.x) > half_x || std::abs(o.y) > half_y)
      fuzz::finding("reset_episode_msg", "a placement off the map or a bad yaw accepted");
  });
  return 0;
}
