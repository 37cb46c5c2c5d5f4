#pragma once
// A sweep point claimed by one process: OUT/<id>/.running holds the claimant's host and pid, created
// exclusively, removed when the point ends. A second process started on the same shard skips the
// points another live process is running instead of computing them again; a claim whose process is
// gone (killed) is taken over.

#include <filesystem>
#include <string>

namespace shaker {

class PointLock {
 public:
  explicit PointLock(const std::filesystem::path& dir, const std::string& name = ".running");
  ~PointLock();
  PointLock(const PointLock&) = delete;
  PointLock& operator=(const PointLock&) = delete;
  bool held() const { return held_; }
  /// Who holds it when this process does not ("host pid").
  const std::string& holder() const { return holder_; }

 private:
  std::filesystem::path file_;
  bool held_ = false;
  std::string holder_;
};

}  // namespace shaker
