#pragma once
// Files that are never seen half-written: written to a temporary name in the same folder, then
// renamed into place (rename is atomic within a file system).

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace ltsim::sim {

// The longest suffix temporary_path_beside adds, ".tmp-PID-N": Linux's largest PID
// (PID_MAX_LIMIT, 4194304) has 7 digits and the 64-bit counter N at most 20.
inline constexpr std::size_t kMaxTemporarySuffixLength = 5 + 7 + 1 + 20;

// Throws std::runtime_error naming the path and the system's reason; no temporary file is left.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// The same for a file written piece by piece (too large to hold): the pieces go to a temporary
// file beside `path`, which commit() renames into place. Destroyed uncommitted (an error on the
// way, an exception), it removes the temporary: `path` is never seen half-written. write and
// commit throw as write_file_atomically does, and the temporary is removed then too.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::filesystem::path& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view bytes);
  void commit();

 private:
  void discard();  // closes and removes the temporary
  [[noreturn]] void fail(const std::string& reason);

  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// A temporary name beside `path`, unique within this machine's processes and threads.
std::filesystem::path temporary_path_beside(const std::filesystem::path& path);

}  // namespace ltsim::sim
