#include <gtest/gtest.h>

#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/sim/terrain.h"

using namespace cassie_irl;
using namespace cassie_irl::sim;

namespace {
Heightfield make(TerrainType t, std::uint64_t seed, const TerrainConfig& c = {}) {
  return generateTerrain(t, 201, 201, 10.0, 10.0, c, seed);
}
}  // namespace

TEST(Terrain, MaximumEqualsCapAndSpawnAreaIsFlat) {
  const TerrainConfig c;
  for (TerrainType t : {TerrainType::kRandom, TerrainType::kGradual, TerrainType::kGravel, TerrainType::kSine}) {
    const Heightfield f = make(t, 3);
    EXPECT_NEAR(f.maxHeight(), c.cap(t), 0.01 * c.cap(t)) << terrainName(t);
    double spawn_max = 0.0, lowest = 1e9;
    for (int r = 0; r < f.nrow; ++r) {
      for (int col = 0; col < f.ncol; ++col) {
        lowest = std::min(lowest, f.at(r, col));
        if (std::hypot(f.x(col), f.y(r)) <= c.spawn_radius) spawn_max = std::max(spawn_max, f.at(r, col));
      }
    }
    EXPECT_EQ(spawn_max, 0.0) << terrainName(t);
    EXPECT_GE(lowest, 0.0) << terrainName(t);
  }
  EXPECT_EQ(make(TerrainType::kFlat, 3).maxHeight(), 0.0);
}

TEST(Terrain, SeedsAreReproducibleAndDistinct) {
  for (TerrainType t : {TerrainType::kRandom, TerrainType::kGradual, TerrainType::kGravel, TerrainType::kSine}) {
    EXPECT_EQ(make(t, 11).height, make(t, 11).height) << terrainName(t);
    EXPECT_NE(make(t, 11).height, make(t, 12).height) << terrainName(t);
  }
}

TEST(Terrain, NamesRoundTripAndUnknownNamesAreRefused) {
  for (const char* n : kTerrainNames) EXPECT_EQ(terrainName(terrainFromName(n)), n);
  try {
    terrainFromName("lava");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'lava'"), std::string::npos);
    EXPECT_NE(msg.find("gravel"), std::string::npos);
  }
}

TEST(Terrain, BilinearLookupMatchesSamples) {
  const Heightfield f = make(TerrainType::kGradual, 5);
  EXPECT_NEAR(f.heightAt(f.x(150), f.y(40)), f.at(40, 150), 1e-6);
  EXPECT_EQ(f.heightAt(50.0, 0.0), 0.0);  // outside the field
}
