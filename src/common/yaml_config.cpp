#include "cassie_irl/common/yaml_config.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Levenshtein distance (insertions, deletions, substitutions), case-insensitive
std::size_t editDistance(const std::string& a_in, const std::string& b_in) {
  const std::string a = lower(a_in), b = lower(b_in);
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string keyName(const YAML::Node& key) {
  try {
    return key.as<std::string>();
  } catch (const YAML::Exception&) {
    std::ostringstream s;
    s << key;
    return s.str();
  }
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void outOfRange(double value, const std::string& range, const std::string& file, const std::string& key,
                const std::string& unit) {
  throw ConfigError("config '" + file + "': " + key + " is " + number(value) + "; the valid range is " + range +
                    (unit.empty() ? "" : " " + unit) + " (fix the value in the file)");
}

}  // namespace

YAML::Node loadYamlFile(const std::string& path, const std::string& what) {
  if (!std::filesystem::exists(path)) {
    throw ConfigError(what + " file '" + path + "' does not exist (" + sim::pathLookupRule() + ")");
  }
  if (std::filesystem::is_directory(path)) {
    throw ConfigError(what + " '" + path + "' is a directory; give the path of a YAML file in it");
  }
  try {
    YAML::Node n = YAML::LoadFile(path);
    return n.IsNull() ? YAML::Node(YAML::NodeType::Map) : n;
  } catch (const YAML::BadFile&) {
    throw ConfigError(what + " file '" + path + "' cannot be read (check its permissions)");
  } catch (const std::ios_base::failure& e) {
    throw ConfigError(what + " file '" + path + "' cannot be read (" + e.what() + ")");
  } catch (const YAML::Exception& e) {
    throw ConfigError(what + " file '" + path + "' is not valid YAML: " + e.what());
  }
}

std::string closestKey(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 3;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(key, c);
    // short keys: one edit at most, so that e.g. "tau" is not taken for "rho"
    const std::size_t limit = std::min(key.size(), c.size()) <= 4 ? 1 : 2;
    if (d <= limit && d < best_d) best = c, best_d = d;
  }
  return best;
}

void checkKeys(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& file,
               const std::string& prefix) {
  if (!node) return;
  if (node.IsNull()) return;  // an empty section: every key at its default
  const std::string section = prefix.empty() ? "the top level" : "'" + prefix.substr(0, prefix.size() - 1) + "'";
  if (!node.IsMap()) {
    throw ConfigError("config '" + file + "': " + section + " must be a mapping of keys to values");
  }
  for (const auto& kv : node) {
    const std::string key = keyName(kv.first);
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    const std::string guess = closestKey(key, allowed);
    throw ConfigError("config '" + file + "': unknown key '" + prefix + key + "'" +
                      (guess.empty() ? "" : " (did you mean '" + prefix + guess + "'?)") + "; valid keys of " +
                      section + " are: " + list);
  }
}

void checkMisspeltKeys(const YAML::Node& node, const std::vector<std::string>& known, const std::string& file,
                       const std::string& prefix) {
  if (!node || !node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string key = keyName(kv.first);
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string guess = closestKey(key, known);
    if (!guess.empty()) {
      throw ConfigError("config '" + file + "': key '" + prefix + key + "' looks like a misspelling of '" + prefix +
                        guess + "', which is read from this file (rename it; other keys are kept as metadata)");
    }
  }
}

void requireRange(double value, double lo, double hi, const std::string& file, const std::string& key,
                  const std::string& unit) {
  if (!(value >= lo && value <= hi)) outOfRange(value, "[" + number(lo) + ", " + number(hi) + "]", file, key, unit);
}

void requireAbove(double value, double lo, double hi, const std::string& file, const std::string& key,
                  const std::string& unit) {
  if (!(value > lo && value <= hi)) outOfRange(value, "(" + number(lo) + ", " + number(hi) + "]", file, key, unit);
}

}  // namespace cassie_irl
