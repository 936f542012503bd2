#include "sim/data_dirs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace ltsim::sim {
namespace {

namespace fs = std::filesystem;

class DataDirsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("ltsim_data_dirs_test_" + std::to_string(::getpid()));
    fs::create_directories(root_ / "prefix" / "bin");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(DataDirsTest, LtsimDataWinsOverEverything) {
  fs::create_directories(root_ / "prefix" / "share" / "ltsim" / "scenes");
  const DataDirs dirs = find_data_dirs((root_ / "data").string(), root_ / "prefix" / "bin" / "ltsim", "/src");
  EXPECT_EQ(dirs.scenes, root_ / "data" / "scenes");
  EXPECT_EQ(dirs.baselines, root_ / "data" / "baselines");
  EXPECT_EQ(dirs.origin, "LTSIM_DATA");
}

TEST_F(DataDirsTest, InstalledExecutableFindsShareBesideItsBinFolder) {
  fs::create_directories(root_ / "prefix" / "share" / "ltsim" / "scenes");
  const DataDirs dirs = find_data_dirs("", root_ / "prefix" / "bin" / "ltsim", "/src");
  EXPECT_EQ(dirs.scenes, root_ / "prefix" / "share" / "ltsim" / "scenes");
  EXPECT_EQ(dirs.scenarios, root_ / "prefix" / "share" / "ltsim" / "scenarios");
  EXPECT_EQ(dirs.baselines, root_ / "prefix" / "share" / "ltsim" / "baselines");
  EXPECT_EQ(dirs.origin, "installation");
}

TEST_F(DataDirsTest, WithoutAnInstallationTheSourceTreeIsUsed) {
  const DataDirs dirs = find_data_dirs("", root_ / "prefix" / "bin" / "ltsim", "/src");
  EXPECT_EQ(dirs.scenes, fs::path("/src/scenes"));
  EXPECT_EQ(dirs.scenarios, fs::path("/src/scenarios"));
  EXPECT_EQ(dirs.baselines, fs::path("/src/tests/baselines"));
  EXPECT_EQ(dirs.origin, "source tree");
}

}  // namespace
}  // namespace ltsim::sim
