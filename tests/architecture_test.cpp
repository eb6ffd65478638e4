// The include graph follows the layers of docs/ARCHITECTURE.md: scripts/check_layers.py fails on any
// include of a header from a layer above (it allows no exceptions today).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace {

TEST(Architecture, IncludesPointDownTheLayers) {
  const std::string cmd =
      std::string("/usr/bin/python3 '") + EXPLORE_SOURCE_DIR + "/scripts/check_layers.py' '" + EXPLORE_SOURCE_DIR + "'";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 0) << "an include points up the layers (see the lines above)";
}

}  // namespace
