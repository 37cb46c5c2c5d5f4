#pragma once
// Errors in user input. Every message names the JSON path (a JSON pointer), the value and the
// allowed range, so a user can fix the spec without reading code. Maps to exit status 2.

#include <stdexcept>
#include <string>
#include <vector>

namespace shaker {

class SpecError : public std::runtime_error {
 public:
  SpecError(const std::string& path, const std::string& what)
      : std::runtime_error(path + ": " + what), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Closest candidate by edit distance, or "" when none is close enough to be a plausible typo.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace shaker
