#include "sim/data_dirs.h"

#include <cstdlib>
#include <system_error>

namespace ltsim::sim {
namespace fs = std::filesystem;

namespace {

DataDirs share_layout(const fs::path& root, const char* origin) {
  return {root / "scenes", root / "scenarios", root / "baselines", origin};
}

}  // namespace

DataDirs find_data_dirs(const std::string& ltsim_data, const fs::path& executable, const fs::path& source_tree) {
  if (!ltsim_data.empty()) return share_layout(ltsim_data, "LTSIM_DATA");
  if (!executable.empty()) {
    const fs::path share = executable.parent_path().parent_path() / "share" / "ltsim";
    std::error_code error;
    if (fs::is_directory(share / "scenes", error)) return share_layout(share, "installation");
  }
  return {source_tree / "scenes", source_tree / "scenarios", source_tree / "tests" / "baselines", "source tree"};
}

const DataDirs& data_dirs() {
  static const DataDirs dirs = [] {
    const char* ltsim_data = std::getenv("LTSIM_DATA");
    std::error_code error;
    const fs::path executable = fs::read_symlink("/proc/self/exe", error);
    return find_data_dirs(ltsim_data ? ltsim_data : "", error ? fs::path() : executable, LTSIM_SOURCE_TREE);
  }();
  return dirs;
}

}  // namespace ltsim::sim
