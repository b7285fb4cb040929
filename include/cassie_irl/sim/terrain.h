// Seeded terrain generators: heightfields with a flat spawn area around the origin.
//
// Terrains of the paper's adaptation stage, each with its height cap: flat (a plane), random
// (independent perturbation per cell, 0.2 m), gradual (smooth rolling ground, 0.3 m), gravel
// (small stones, 0.1 m) and sine (sine waves in x and y, 0.4 m). Heights are >= 0, exactly 0 on
// the spawn disc, and the field's maximum equals the cap.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cassie_irl::sim {

enum class TerrainType { kFlat, kRandom, kGradual, kGravel, kSine };

constexpr std::array<const char*, 5> kTerrainNames = {"flat", "random", "gradual", "gravel", "sine"};

// throws ConfigError listing the valid names when the name is unknown
TerrainType terrainFromName(const std::string& name);
std::string terrainName(TerrainType type);

struct TerrainConfig {
  // height caps (m) per terrain
  double random_cap = 0.2;
  double gradual_cap = 0.3;
  double gravel_cap = 0.1;
  double sine_cap = 0.4;
  double spawn_radius = 1.0;        // flat disc around the origin (m)
  double blend_width = 1.0;         // ramp from the flat disc to the full terrain (m)
  double gradual_wavelength = 2.0;  // spacing of the smooth terrain's control points (m)
  double gravel_stone_radius = 0.15;
  double gravel_density = 8.0;  // stones per square metre
  double sine_wavelength = 2.5;

  double cap(TerrainType type) const;
};

// a heightfield grid in MuJoCo's layout: row r at y = (2r/(nrow-1) - 1) half_y, column c at
// x = (2c/(ncol-1) - 1) half_x; heights in metres, row-major
struct Heightfield {
  int nrow = 0;
  int ncol = 0;
  double half_x = 0.0;
  double half_y = 0.0;
  std::vector<float> height;

  double maxHeight() const;
  double at(int row, int col) const { return height[static_cast<std::size_t>(row) * ncol + col]; }
  double x(int col) const { return (2.0 * col / (ncol - 1) - 1.0) * half_x; }
  double y(int row) const { return (2.0 * row / (nrow - 1) - 1.0) * half_y; }
  // bilinear height at (x, y); 0 outside the field
  double heightAt(double x, double y) const;
};

// Map seeds: training draws from [0, 2^63), evaluation from [2^63, 2^64), so that a map an
// agent is evaluated on is never one it was trained on (env::ImitationEnv, eval_adaptation,
// sim_bridge's ~evaluation_map)
std::uint64_t trainingMapSeed(std::uint64_t env_seed, std::uint64_t episode);
std::uint64_t evaluationMapSeed(std::uint64_t index);
bool isEvaluationMapSeed(std::uint64_t seed);

// generates a terrain; flat gives all zeros. Deterministic for (type, size, config, seed).
Heightfield generateTerrain(TerrainType type, int nrow, int ncol, double half_x, double half_y,
                            const TerrainConfig& config, std::uint64_t seed);

}  // namespace cassie_irl::sim
