#include "sim/files/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace ltsim::sim {

std::filesystem::path temporary_path_beside(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  return path.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFileWriter writer(path);
  writer.write(bytes);
  writer.commit();
}

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path)
    : path_(path), temporary_(temporary_path_beside(path)), file_(std::fopen(temporary_.c_str(), "wb")) {
  if (file_ == nullptr) throw std::runtime_error(path_.string() + ": cannot write: " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) discard();
}

void AtomicFileWriter::discard() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFileWriter::fail(const std::string& reason) {
  discard();
  throw std::runtime_error(path_.string() + ": cannot write: " + reason);
}

void AtomicFileWriter::write(std::string_view bytes) {
  if (file_ == nullptr) throw std::logic_error(path_.string() + ": written after commit or a failure");
  // The first failure's errno is the reason (ENOSPC, EFBIG, EIO, ...).
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail(std::strerror(errno));
}

void AtomicFileWriter::commit() {
  if (file_ == nullptr) throw std::logic_error(path_.string() + ": committed twice or after a failure");
  if (std::fflush(file_) != 0) fail(std::strerror(errno));
  std::FILE* const file = std::exchange(file_, nullptr);
  if (std::fclose(file) != 0) fail(std::strerror(errno));
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) fail(error.message());
  committed_ = true;
}

}  // namespace ltsim::sim
