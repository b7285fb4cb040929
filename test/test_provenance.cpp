// gitCommit() runs git on the package root (CASSIE_IRL_ROOT, or where the library lies) without a
// shell: a root whose name holds quotes or shell syntax is one argument, never a command.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cassie_irl/common/provenance.h"

namespace {

namespace fs = std::filesystem;

// CASSIE_IRL_ROOT set for the scope of one test
class ScopedRoot {
 public:
  explicit ScopedRoot(const std::string& root) {
    if (const char* old = std::getenv("CASSIE_IRL_ROOT")) old_ = old, had_ = true;
    setenv("CASSIE_IRL_ROOT", root.c_str(), 1);
  }
  ~ScopedRoot() { had_ ? setenv("CASSIE_IRL_ROOT", old_.c_str(), 1) : unsetenv("CASSIE_IRL_ROOT"); }

 private:
  std::string old_;
  bool had_ = false;
};

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(Provenance, AShellCommandInThePackageRootIsNeverRun) {
  const fs::path base = freshDir("cassie_irl_provenance_injection");
  const fs::path marker = base / "ran";
  // closes the single quotes the shell command once put around the root, then runs touch
  const std::string root = (base / "x").string() + "'; touch '" + marker.string() + "'; echo '";
  ScopedRoot scoped(root);
  EXPECT_EQ(cassie_irl::gitCommit(), "unknown");
  EXPECT_FALSE(fs::exists(marker)) << "the package root's text was run as a shell command";
}

TEST(Provenance, ACheckoutWhoseNameHoldsQuotesAndSpacesGivesItsCommit) {
  const fs::path repo = freshDir("cassie_irl_provenance_repo") / "it's a \"checkout\" $(x)";
  fs::create_directories(repo);
  const std::string git = "git -C \"$CASSIE_IRL_TEST_REPO\" -c user.name=t -c user.email=t@t.invalid ";
  setenv("CASSIE_IRL_TEST_REPO", repo.c_str(), 1);
  ASSERT_EQ(std::system((git + "init -q && " + git + "commit -q --allow-empty -m x").c_str()), 0) << repo;
  unsetenv("CASSIE_IRL_TEST_REPO");
  ScopedRoot scoped(repo.string());
  const std::string commit = cassie_irl::gitCommit();
  EXPECT_NE(commit, "unknown");
  EXPECT_GE(commit.size(), 7u) << commit;
  EXPECT_EQ(commit.find_first_not_of("0123456789abcdef"), std::string::npos) << commit;
}
