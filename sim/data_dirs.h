#pragma once
// Where ltsim's shipped data is (scenes, scenarios, regression baselines), so that a copied or
// installed ltsim finds it wherever it is:
//   1. $LTSIM_DATA, when set: a folder laid out like an installation's share/ltsim;
//   2. <the executable's folder>/../share/ltsim, when it has a scenes folder (cmake --install);
//   3. the source tree the build came from (a build tree's ltsim).

#include <filesystem>
#include <string>

namespace ltsim::sim {

struct DataDirs {
  std::filesystem::path scenes;     // share/ltsim/scenes, or the source tree's scenes
  std::filesystem::path scenarios;  // share/ltsim/scenarios, or scenarios
  std::filesystem::path baselines;  // share/ltsim/baselines, or tests/baselines
  std::string origin;               // "LTSIM_DATA", "installation" or "source tree"
};

// Looked up once per process.
const DataDirs& data_dirs();

// The rules above for a given environment, for tests. `ltsim_data` empty: LTSIM_DATA unset.
DataDirs find_data_dirs(const std::string& ltsim_data, const std::filesystem::path& executable,
                        const std::filesystem::path& source_tree);

}  // namespace ltsim::sim
