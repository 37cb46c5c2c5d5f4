#include "run/point_id.h"

#include <cstdint>
#include <cstdio>

namespace shaker {

namespace {

bool allowed(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '=' || c == ',' || c == '+' || c == '-';
}

/// FNV-1a, 32 bits: stable across builds and platforms (std::hash is neither).
std::uint32_t fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

}  // namespace

std::string safe_point_id(const std::string& label) {
  std::string id;
  bool changed = false;
  for (char c : label) {
    changed = changed || !allowed(c);
    id += allowed(c) ? c : '_';
  }
  // "." and ".." are the only dangerous components made of allowed characters; a point id starts
  // with its index, but a label without one is guarded too.
  if (id == "." || id == "..") id = "_", changed = true;
  if (!changed && id.size() <= kMaxPointIdLength) return id;
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "-%08x", static_cast<unsigned>(fnv1a(label)));
  return id.substr(0, kMaxPointIdLength - 9) + suffix;
}

}  // namespace shaker
