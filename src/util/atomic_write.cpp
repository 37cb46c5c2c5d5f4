#include "util/atomic_write.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace shaker {

namespace {

/// Removes the temporary file unless released: every way out of a failed write leaves no debris.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path p) : path_(std::move(p)) {}
  ~TemporaryFile() {
    if (!released_) {
      std::error_code ec;
      std::filesystem::remove(path_, ec);
    }
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void release() { released_ = true; }

 private:
  std::filesystem::path path_;
  bool released_ = false;
};

std::string reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

}  // namespace

void write_file_atomic(const std::filesystem::path& file, const std::string& content) {
  std::filesystem::create_directories(file.parent_path().empty() ? "." : file.parent_path());
  std::filesystem::path tmp_path = file;
  tmp_path += ".tmp." + std::to_string(::getpid());
  TemporaryFile tmp(tmp_path);
  {
    errno = 0;
    std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + file.string() + reason());
    out << content;
    out.close();  // a full disk may show only when the buffer is flushed here
    if (out.fail()) throw std::runtime_error("write failed: " + file.string() + reason() + " (nothing written)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp.path(), file, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.path().string() + " to " + file.string() + ": " + ec.message());
  tmp.release();
}

}  // namespace shaker
