#include "cassie_irl/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::sim {
namespace {

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// raw shapes before the spawn blend and scaling; any non-negative scale
void fillRandom(Heightfield& f, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& h : f.height) h = u(rng);
}

void fillGradual(Heightfield& f, const TerrainConfig& c, std::mt19937_64& rng) {
  // smooth interpolation (bicubic-like through smoothstep weights) of random control points
  const int nx = static_cast<int>(std::ceil(2.0 * f.half_x / c.gradual_wavelength)) + 2;
  const int ny = static_cast<int>(std::ceil(2.0 * f.half_y / c.gradual_wavelength)) + 2;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> ctrl(static_cast<std::size_t>(nx) * ny);
  for (double& v : ctrl) v = u(rng);
  for (int r = 0; r < f.nrow; ++r) {
    const double gy = (f.y(r) + f.half_y) / c.gradual_wavelength;
    const int iy = std::min(static_cast<int>(gy), ny - 2);
    const double ty = smoothstep(gy - iy);
    for (int col = 0; col < f.ncol; ++col) {
      const double gx = (f.x(col) + f.half_x) / c.gradual_wavelength;
      const int ix = std::min(static_cast<int>(gx), nx - 2);
      const double tx = smoothstep(gx - ix);
      auto g = [&](int i, int j) { return ctrl[static_cast<std::size_t>(j) * nx + i]; };
      const double v = (1 - ty) * ((1 - tx) * g(ix, iy) + tx * g(ix + 1, iy)) +
                       ty * ((1 - tx) * g(ix, iy + 1) + tx * g(ix + 1, iy + 1));
      f.height[static_cast<std::size_t>(r) * f.ncol + col] = static_cast<float>(v);
    }
  }
}

void fillGravel(Heightfield& f, const TerrainConfig& c, std::mt19937_64& rng) {
  // rounded stones of random radius and height dropped at random places; heights take the max
  const double area = 4.0 * f.half_x * f.half_y;
  const int stones = static_cast<int>(area * c.gravel_density);
  std::uniform_real_distribution<double> ux(-f.half_x, f.half_x), uy(-f.half_y, f.half_y);
  std::uniform_real_distribution<double> urad(0.4, 1.0), uh(0.3, 1.0);
  const double dx = 2.0 * f.half_x / (f.ncol - 1), dy = 2.0 * f.half_y / (f.nrow - 1);
  std::fill(f.height.begin(), f.height.end(), 0.0f);
  for (int s = 0; s < stones; ++s) {
    const double cx = ux(rng), cy = uy(rng);
    const double rad = c.gravel_stone_radius * urad(rng), h = uh(rng);
    const int c0 = std::max(0, static_cast<int>((cx - rad + f.half_x) / dx));
    const int c1 = std::min(f.ncol - 1, static_cast<int>((cx + rad + f.half_x) / dx) + 1);
    const int r0 = std::max(0, static_cast<int>((cy - rad + f.half_y) / dy));
    const int r1 = std::min(f.nrow - 1, static_cast<int>((cy + rad + f.half_y) / dy) + 1);
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) {
        const double d2 = (std::pow(f.x(col) - cx, 2) + std::pow(f.y(r) - cy, 2)) / (rad * rad);
        if (d2 >= 1.0) continue;
        float& cell = f.height[static_cast<std::size_t>(r) * f.ncol + col];
        cell = std::max(cell, static_cast<float>(h * std::sqrt(1.0 - d2)));
      }
    }
  }
}

void fillSine(Heightfield& f, const TerrainConfig& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  const double px = phase(rng), py = phase(rng);
  const double k = 2.0 * M_PI / c.sine_wavelength;
  for (int r = 0; r < f.nrow; ++r) {
    for (int col = 0; col < f.ncol; ++col) {
      const double v = 0.5 + 0.25 * (std::sin(k * f.x(col) + px) + std::sin(k * f.y(r) + py));
      f.height[static_cast<std::size_t>(r) * f.ncol + col] = static_cast<float>(v);
    }
  }
}

}  // namespace

std::uint64_t trainingMapSeed(std::uint64_t env_seed, std::uint64_t episode) {
  // splitmix64 of (env seed, episode), top bit cleared
  std::uint64_t z = env_seed * 0x9e3779b97f4a7c15ull + episode + 0x632be59bd9b4e019ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return z & ~(1ull << 63);
}

std::uint64_t evaluationMapSeed(std::uint64_t index) { return (1ull << 63) | (index & ~(1ull << 63)); }

bool isEvaluationMapSeed(std::uint64_t seed) { return (seed >> 63) != 0; }

TerrainType terrainFromName(const std::string& name) {
  for (std::size_t i = 0; i < kTerrainNames.size(); ++i) {
    if (name == kTerrainNames[i]) return static_cast<TerrainType>(i);
  }
  std::string valid;
  for (const char* n : kTerrainNames) valid += std::string(valid.empty() ? "" : ", ") + n;
  throw ConfigError("unknown terrain '" + name + "'; valid terrain names are: " + valid);
}

std::string terrainName(TerrainType type) { return kTerrainNames[static_cast<std::size_t>(type)]; }

double TerrainConfig::cap(TerrainType type) const {
  switch (type) {
    case TerrainType::kFlat:
      return 0.0;
    case TerrainType::kRandom:
      return random_cap;
    case TerrainType::kGradual:
      return gradual_cap;
    case TerrainType::kGravel:
      return gravel_cap;
    case TerrainType::kSine:
      return sine_cap;
  }
  return 0.0;
}

double Heightfield::maxHeight() const { return height.empty() ? 0.0 : *std::max_element(height.begin(), height.end()); }

double Heightfield::heightAt(double px, double py) const {
  if (nrow < 2 || ncol < 2) return 0.0;
  const double gx = (px / half_x + 1.0) * 0.5 * (ncol - 1);
  const double gy = (py / half_y + 1.0) * 0.5 * (nrow - 1);
  if (gx < 0 || gy < 0 || gx > ncol - 1 || gy > nrow - 1) return 0.0;
  const int c0 = std::min(static_cast<int>(gx), ncol - 2), r0 = std::min(static_cast<int>(gy), nrow - 2);
  const double tx = gx - c0, ty = gy - r0;
  return (1 - ty) * ((1 - tx) * at(r0, c0) + tx * at(r0, c0 + 1)) +
         ty * ((1 - tx) * at(r0 + 1, c0) + tx * at(r0 + 1, c0 + 1));
}

Heightfield generateTerrain(TerrainType type, int nrow, int ncol, double half_x, double half_y,
                            const TerrainConfig& config, std::uint64_t seed) {
  if (nrow < 2 || ncol < 2 || !(half_x > 0) || !(half_y > 0)) {
    throw InvalidArgument("a heightfield needs at least 2 x 2 samples and a positive size, got " +
                          std::to_string(nrow) + " x " + std::to_string(ncol));
  }
  const double cap = config.cap(type);
  if (type != TerrainType::kFlat && !(cap > 0)) {
    throw ConfigError("the height cap of terrain '" + terrainName(type) + "' must be > 0");
  }
  Heightfield f;
  f.nrow = nrow;
  f.ncol = ncol;
  f.half_x = half_x;
  f.half_y = half_y;
  f.height.assign(static_cast<std::size_t>(nrow) * ncol, 0.0f);
  if (type == TerrainType::kFlat) return f;

  // one stream per (seed, terrain) so terrains of the same seed are unrelated
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(type) + 0x9e3779b9u};
  std::mt19937_64 rng(seq);
  switch (type) {
    case TerrainType::kRandom:
      fillRandom(f, rng);
      break;
    case TerrainType::kGradual:
      fillGradual(f, config, rng);
      break;
    case TerrainType::kGravel:
      fillGravel(f, config, rng);
      break;
    case TerrainType::kSine:
      fillSine(f, config, rng);
      break;
    case TerrainType::kFlat:
      break;
  }
  // flatten the spawn disc, ramp to full terrain, then scale so the maximum equals the cap
  float lowest = 1e30f;
  for (float h : f.height) lowest = std::min(lowest, h);
  for (int r = 0; r < nrow; ++r) {
    for (int c = 0; c < ncol; ++c) {
      const double dist = std::hypot(f.x(c), f.y(r));
      const double w = smoothstep((dist - config.spawn_radius) / config.blend_width);
      float& h = f.height[static_cast<std::size_t>(r) * ncol + c];
      h = static_cast<float>((h - lowest) * w);
    }
  }
  const double peak = f.maxHeight();
  if (peak <= 0) return f;
  const float scale = static_cast<float>(cap / peak);
  for (float& h : f.height) h *= scale;
  return f;
}

}  // namespace cassie_irl::sim
