// The include graph follows the layers of docs/ARCHITECTURE.md: scripts/check_layers.py fails on any
// include of a header from a layer above, or from a sibling on its own level (io, learn and report are
// separate components on core), and allows no exceptions today.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_util.h"

namespace {

TEST(Architecture, IncludesPointDownTheLayers) {
  const std::string cmd =
      std::string("/usr/bin/python3 '") + EXPLORE_SOURCE_DIR + "/scripts/check_layers.py' '" + EXPLORE_SOURCE_DIR + "'";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 0) << "an include points up the layers (see the lines above)";
}

// The script itself fails on a tree with a sideways include (learn -> io) and an upward one (core ->
// the full library's public header), and passes the same tree without them.
TEST(Architecture, TheCheckRefusesSidewaysAndUpwardIncludes) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(testing::TempDir()) / "layers_tree";
  fs::remove_all(root);
  fs::create_directories(root / "src/explore/learn");
  fs::create_directories(root / "src/explore/io");
  fs::create_directories(root / "src/explore/core");
  fs::create_directories(root / "include/explore");
  std::ofstream(root / "src/explore/io/format.h") << "#pragma once\n";
  std::ofstream(root / "include/explore/evaluation.h") << "#pragma once\n";
  std::ofstream(root / "src/explore/core/fine.cpp") << "#include \"explore/error.h\"\n";
  auto check = [&](const std::string& log) {
    const std::string cmd = std::string("/usr/bin/python3 '") + EXPLORE_SOURCE_DIR + "/scripts/check_layers.py' '" +
                            root.string() + "' > '" + log + "'";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  const std::string log = (root / "log.txt").string();
  EXPECT_EQ(check(log), 0) << "a tree with no bad include";
  std::ofstream(root / "src/explore/learn/model.cpp") << "#include \"explore/io/format.h\"\n";
  std::ofstream(root / "src/explore/core/bad.cpp") << "#include \"explore/evaluation.h\"\n";
  EXPECT_EQ(check(log), 1);
  const std::string out = explore_test::read_text(log);
  EXPECT_NE(out.find("learn includes io/format.h, a layer beside it"), std::string::npos) << out;
  EXPECT_NE(out.find("core includes the public header evaluation.h of api"), std::string::npos) << out;
  fs::remove_all(root);
}

}  // namespace
