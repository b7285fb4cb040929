#include "cassie_irl/common/checkpoint_store.h"

#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "cassie_irl/common/files.h"

namespace fs = std::filesystem;

namespace cassie_irl {

namespace {

constexpr const char* kManifest = "MANIFEST.yaml";

std::string generationName(long step) {
  std::ostringstream o;
  o << std::setw(12) << std::setfill('0') << step;
  return o.str();
}

void syncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

CheckpointStore::CheckpointStore(std::string run_dir, int keep)
    : run_dir_(std::move(run_dir)), root_(run_dir_ + "/checkpoints"), keep_(std::max(1, keep)) {}

CheckpointStore::Generation CheckpointStore::write(long step,
                                                   const std::function<void(const std::string&)>& write_files) {
  std::error_code ec;
  fs::create_directories(root_, ec);
  if (ec) throw IoError("cannot create the checkpoint folder '" + root_ + "': " + ec.message());
  const std::string name = generationName(step);
  const std::string tmp = root_ + "/.writing-" + name + "-" + std::to_string(::getpid());
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw IoError("cannot create '" + tmp + "': " + ec.message());
  try {
    write_files(tmp);
    YAML::Emitter y;
    y << YAML::BeginMap << YAML::Key << "format" << YAML::Value << "cassie_irl_checkpoint_v1";
    y << YAML::Key << "step" << YAML::Value << step << YAML::Key << "files" << YAML::Value << YAML::BeginMap;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(tmp)) {
      if (e.is_regular_file()) files.push_back(e.path().filename().string());
    }
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      std::uint64_t size = 0;
      const std::uint32_t crc = crc32OfFile(tmp + "/" + f, &size);
      y << YAML::Key << f << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "size" << YAML::Value << size
        << YAML::Key << "crc32" << YAML::Value << crc << YAML::EndMap;
    }
    y << YAML::EndMap << YAML::EndMap;
    writeFileAtomic(tmp + "/" + kManifest, std::string(y.c_str()) + "\n");
    syncDirectory(tmp);
    const std::string final_dir = root_ + "/" + name;
    fs::remove_all(final_dir, ec);  // a generation of this step from an earlier sitting
    fs::rename(tmp, final_dir, ec);
    if (ec) throw IoError("cannot move the checkpoint '" + tmp + "' into place: " + ec.message());
    syncDirectory(root_);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  // keep the newest keep_ generations (and drop the leftovers of writes that were killed)
  std::vector<Generation> all = generations();
  for (std::size_t i = static_cast<std::size_t>(keep_); i < all.size(); ++i) fs::remove_all(all[i].dir, ec);
  for (const auto& e : fs::directory_iterator(root_, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(".writing-", 0) == 0 && e.path().string() != tmp) fs::remove_all(e.path(), ec);
  }
  return Generation{step, root_ + "/" + name};
}

std::vector<CheckpointStore::Generation> CheckpointStore::generations() const {
  std::vector<Generation> out;
  std::error_code ec;
  if (!fs::is_directory(root_, ec)) return out;
  for (const auto& e : fs::directory_iterator(root_, ec)) {
    const std::string n = e.path().filename().string();
    if (!e.is_directory() || n.empty() || !std::all_of(n.begin(), n.end(), ::isdigit)) continue;
    out.push_back(Generation{std::stol(n), e.path().string()});
  }
  std::sort(out.begin(), out.end(), [](const Generation& a, const Generation& b) { return a.step > b.step; });
  return out;
}

std::string CheckpointStore::verify(const Generation& g) {
  const std::string manifest = g.dir + "/" + kManifest;
  if (!fs::exists(manifest)) return "no " + std::string(kManifest) + " (the write was interrupted)";
  YAML::Node m;
  try {
    m = YAML::LoadFile(manifest);
  } catch (const YAML::Exception& e) {
    return std::string(kManifest) + " is not valid YAML: " + e.what();
  }
  try {
    if (!m.IsMap() || m["format"].as<std::string>("") != "cassie_irl_checkpoint_v1" || !m["files"].IsMap()) {
      return std::string(kManifest) + " is not a cassie_irl_checkpoint_v1 manifest";
    }
    if (m["step"].as<long>() != g.step) return "its manifest names step " + m["step"].as<std::string>();
    // every file of the folder is listed (a manifest of no files, or one that leaves a file out,
    // would let that file go unchecked)
    if (m["files"].size() == 0) return std::string(kManifest) + " lists no files";
    for (const auto& e : fs::directory_iterator(g.dir)) {
      const std::string name = e.path().filename().string();
      if (name != kManifest && !m["files"][name]) return name + " is not listed in " + kManifest;
    }
    for (const auto& f : m["files"]) {
      const std::string name = f.first.as<std::string>();
      const std::string path = g.dir + "/" + name;
      if (name.find('/') != std::string::npos || !fs::exists(path)) return name + " is missing";
      std::uint64_t size = 0;
      const std::uint32_t crc = crc32OfFile(path, &size);
      if (size != f.second["size"].as<std::uint64_t>()) {
        return name + " has " + std::to_string(size) + " bytes where the manifest says " +
               f.second["size"].as<std::string>() + " (truncated?)";
      }
      if (crc != f.second["crc32"].as<std::uint32_t>()) return name + " does not match its CRC-32 (corrupted)";
    }
  } catch (const std::exception& e) {
    return std::string(kManifest) + " cannot be checked: " + e.what();
  }
  return "";
}

std::optional<CheckpointStore::Generation> CheckpointStore::loadNewest(
    const std::function<std::string(const Generation&)>& accept, std::ostream* log,
    std::vector<std::string>* reasons) const {
  for (const Generation& g : generations()) {
    std::string why = verify(g);
    if (why.empty()) {
      try {
        why = accept(g);
      } catch (const std::exception& e) {
        why = e.what();
      }
    }
    if (why.empty()) return g;
    const std::string line = "checkpoint " + g.dir + " is not usable: " + why;
    if (reasons) reasons->push_back(line);
    if (log) *log << "[checkpoint] warning: " << line << "; trying the previous one\n";
  }
  return std::nullopt;
}

}  // namespace cassie_irl
