#include "run/point_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace shaker {
namespace {

std::string this_host() {
  char h[256] = {};
  if (gethostname(h, sizeof h - 1) != 0) return "?";
  return h;
}

bool try_create(const std::filesystem::path& f) {
  const int fd = ::open(f.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) return false;
  const std::string text = this_host() + " " + std::to_string(::getpid()) + "\n";
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  return ok;
}

}  // namespace

PointLock::PointLock(const std::filesystem::path& dir, const std::string& name) : file_(dir / name) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (int attempt = 0; attempt < 2 && !held_; ++attempt) {
    if (try_create(file_)) {
      held_ = true;
      break;
    }
    std::ifstream in(file_);
    std::string host;
    long pid = 0;
    in >> host >> pid;
    holder_ = host + " " + std::to_string(pid);
    // Another process on this machine that is still alive holds it; on another machine (a shared
    // file system) a claim cannot be checked and is respected.
    const bool alive = host != this_host() || (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM));
    if (alive) return;
    std::filesystem::remove(file_, ec);  // the claimant is gone: take the point over
  }
}

PointLock::~PointLock() {
  if (!held_) return;
  std::error_code ec;
  std::filesystem::remove(file_, ec);
}

}  // namespace shaker
