// A checkpoint generation's MANIFEST.yaml (common/checkpoint_store.h): the input is the manifest
// of a generation folder holding the files a learner writes; CheckpointStore::verify and
// loadNewest must answer with a reason or accept, never throw or crash.
#include <filesystem>
#include <sstream>

#include "cassie_irl/common/checkpoint_store.h"
#include "checkpoint_fixture.h"
#include "fuzz_common.h"

using namespace cassie_irl;
namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile run("run");
  static const std::string gen_dir = [] {
    const std::string d = run.path() + "/checkpoints/000000012000";
    fs::create_directories(d);
    fuzz::writeCheckpointFiles(d);
    return d;
  }();
  {
    std::ofstream m(gen_dir + "/MANIFEST.yaml", std::ios::binary | std::ios::trunc);
    m.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fuzz::expectDocumentedErrors("checkpoint_manifest", [&] {
    const std::string why = CheckpointStore::verify({fuzz::kCheckpointStep, gen_dir});
    CheckpointStore store(run.path());
    std::ostringstream log;
    const auto g = store.loadNewest([](const CheckpointStore::Generation&) { return std::string(); }, &log);
    if (why.empty() != g.has_value()) fuzz::finding("checkpoint_manifest", "verify and loadNewest disagree");
  });
  return 0;
}
