#include "sim/files/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace ltsim::sim {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("ltsim_atomic_file_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string read(const fs::path& path) const {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) names.push_back(entry.path().filename());
    return names;
  }

  fs::path folder_;
};

TEST_F(AtomicFileTest, WritesTheBytesAndReplacesAnOlderFile) {
  const std::string bytes("a\0b\nc", 5);  // binary, with a NUL
  write_file_atomically(folder_ / "out.bin", bytes);
  EXPECT_EQ(read(folder_ / "out.bin"), bytes);
  write_file_atomically(folder_ / "out.bin", "new");
  EXPECT_EQ(read(folder_ / "out.bin"), "new");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.bin"});  // no temporary left
}

TEST_F(AtomicFileTest, AFailureNamesThePathAndTheReasonAndLeavesNothing) {
  try {
    write_file_atomically(folder_ / "missing" / "out.txt", "x");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (folder_ / "missing" / "out.txt").string() +
                                         ": cannot write: No such file or directory");
  }
  // The rename fails onto a folder: the temporary it wrote is removed.
  fs::create_directories(folder_ / "a_folder" / "inside");
  EXPECT_THROW(write_file_atomically(folder_ / "a_folder", "x"), std::runtime_error);
  EXPECT_EQ(entries(), std::vector<std::string>{"a_folder"});
}

TEST_F(AtomicFileTest, AWriterShowsTheFileOnlyWhenCommitted) {
  {
    AtomicFileWriter writer(folder_ / "out.txt");
    writer.write("first ");
    writer.write("second");
    EXPECT_FALSE(fs::exists(folder_ / "out.txt"));  // only the temporary so far
    EXPECT_EQ(entries().size(), 1u);
    writer.commit();
    EXPECT_THROW(writer.write("more"), std::logic_error);
  }
  EXPECT_EQ(read(folder_ / "out.txt"), "first second");
  {
    // Left uncommitted (an error on the way): the older file stays and no temporary is left.
    AtomicFileWriter writer(folder_ / "out.txt");
    writer.write("half");
  }
  EXPECT_EQ(read(folder_ / "out.txt"), "first second");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
  // Committed onto a folder: the rename fails, naming the path, and the temporary goes.
  fs::create_directories(folder_ / "a_folder" / "inside");
  AtomicFileWriter onto_folder(folder_ / "a_folder");
  onto_folder.write("x");
  try {
    onto_folder.commit();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind((folder_ / "a_folder").string() + ": cannot write: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(entries().size(), 2u);  // out.txt and a_folder
  EXPECT_THROW(AtomicFileWriter(folder_ / "missing" / "out.txt"), std::runtime_error);
}

TEST(TemporaryPathBeside, IsPathDotTmpPidCounterUniqueAcrossThreads) {
  const std::regex scheme("/some/file\\.csv\\.tmp-" + std::to_string(::getpid()) + "-[0-9]+");
  std::set<std::string> names;
  std::mutex mutex;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) {
        const std::string name = temporary_path_beside("/some/file.csv").string();
        const std::lock_guard<std::mutex> lock(mutex);
        names.insert(name);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(names.size(), 4000u);
  for (const std::string& name : names) {
    ASSERT_TRUE(std::regex_match(name, scheme)) << name;
    EXPECT_LE(name.size() - std::string("/some/file.csv").size(), kMaxTemporarySuffixLength);
  }
}

}  // namespace
}  // namespace ltsim::sim
