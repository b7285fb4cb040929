// Installed binaries find the package's files beside them, not in the checkout they were built
// from (issue 19, defect 6): a tool and the core library copied into PREFIX/lib, the package's
// files into PREFIX/share/cassie_irl (the layout catkin_make install writes), run from another
// folder, read PREFIX's config. The prefix's imitation config is changed (200-step episodes) so
// the output tells which file was read.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

TEST(InstallLayout, AnInstalledToolReadsThePackageFilesBesideIt) {
  const fs::path prefix = fs::path(testing::TempDir()) / "cassie_irl_install_prefix";
  fs::remove_all(prefix);
  fs::create_directories(prefix / "lib/cassie_irl");
  fs::create_directories(prefix / "share/cassie_irl");
  fs::copy_file(fs::path(CASSIE_IRL_LIB_DIR) / "libcassie_irl_core.so", prefix / "lib/libcassie_irl_core.so");
  fs::copy_file(fs::path(CASSIE_IRL_BIN_DIR) / "eval_imitation", prefix / "lib/cassie_irl/eval_imitation");
  fs::permissions(prefix / "lib/cassie_irl/eval_imitation", fs::perms::owner_all);
  for (const char* d : {"config", "urdf"}) {
    fs::copy(d, prefix / "share/cassie_irl" / d, fs::copy_options::recursive);
  }
  fs::copy_file("package.xml", prefix / "share/cassie_irl/package.xml");
  // the installed copy of the imitation config differs from the checkout's: 200-step episodes
  const fs::path env = prefix / "share/cassie_irl/config/imitation.yaml";
  std::stringstream text;
  text << std::ifstream(env).rdbuf();
  const std::string changed =
      std::regex_replace(text.str(), std::regex("episode_steps: *[0-9]+"), "episode_steps: 200");
  ASSERT_NE(changed, text.str()) << "config/imitation.yaml has no episode_steps key to change";
  std::ofstream(env) << changed;

  // run from an empty folder, with the prefix's library ahead of the build tree's
  const fs::path cwd = prefix / "elsewhere";
  fs::create_directories(cwd);
  const std::string command = "cd '" + cwd.string() + "' && env -u CASSIE_IRL_ROOT LD_LIBRARY_PATH='" +
                              (prefix / "lib").string() + "' '" + (prefix / "lib/cassie_irl/eval_imitation").string() +
                              "' config/policies/expert_mlp.yaml --episodes 1 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe);
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  const int status = pclose(pipe.release());
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;  // the expert meets its bar on 200 steps too
  EXPECT_NE(out.find("episodes of up to 200 steps"), std::string::npos)
      << "the installed tool did not read the installed config:\n"
      << out;
}
