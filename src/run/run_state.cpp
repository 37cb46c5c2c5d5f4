#include "run/run_state.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "run/point_lock.h"
#include "util/build_info.h"
#include "util/state_archive.h"

namespace shaker {

std::string text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

SavedState capture_state(const Backend& backend, const Scene& scene, const std::string& phase) {
  SavedState s;
  s.backend = backend.name();
  s.phase = phase;
  s.t = backend.time();
  s.steps = backend.steps_taken();
  const ContainerState c = backend.container();
  s.container_y = c.y, s.container_vy = c.vy;
  ParticleState p;
  backend.read_state(p);
  s.particles.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    s.particles[i] = {p.x[i], p.y[i] - c.y, p.d[i], p.vx[i], p.vy[i] - c.vy, p.omega[i]};
  s.d_mean = scene.particles.d_mean();
  s.backend_state = backend.save_state();
  s.spec_summary = scene.description.empty() ? std::to_string(p.size()) + " particles" : scene.description;
  return s;
}

std::string settle_cache_key(const Scene& scene, const std::string& backend, double dt, bool with_build) {
  nlohmann::json spec = scene.source;
  for (const char* key : {"vibration", "observables", "frames", "description", "box2d"}) spec.erase(key);
  if (spec.contains("run") && spec["run"].is_object())
    for (const char* key : {"warmup_cycles", "measure_cycles", "until", "duration"}) spec["run"].erase(key);
  char dt_hex[40];
  std::snprintf(dt_hex, sizeof dt_hex, "%a", dt);
  const nlohmann::json key = {{"spec", spec}, {"backend", backend}, {"dt", dt_hex}, {"build", with_build ? git_describe() : ""}};
  return text_hash(key.dump());
}

std::string checkpoint_key(const Scene& scene, const std::string& backend) {
  const nlohmann::json key = {{"spec", scene.source}, {"backend", backend}, {"measure_cycles", scene.run.measure_cycles},
                              {"build", git_describe()}, {"flags", SHAKER_BUILD_FLAGS}};
  return text_hash(key.dump());
}

SettleCacheEntry::SettleCacheEntry(std::filesystem::path dir, const std::string& key)
    : dir_(std::move(dir)), file_(dir_ / (key + ".state")), lock_(dir_ / (key + ".lock")) {}

SettleCacheEntry::~SettleCacheEntry() = default;

std::optional<SavedState> SettleCacheEntry::find() {
  const auto read = [&]() -> std::optional<SavedState> {
    std::error_code ec;
    if (!std::filesystem::exists(file_, ec)) return std::nullopt;
    try {
      return read_saved_state(file_);
    } catch (const std::exception&) {
      return std::nullopt;  // a damaged entry is made again
    }
  };
  // Another process settling the same bed is waited for (settling is seconds; ten minutes at most).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  for (;;) {
    if (auto s = read()) return s;
    auto lock = std::make_unique<PointLock>(dir_, lock_.filename().string());
    if (lock->held()) {
      if (auto s = read()) return s;  // written between the two looks
      held_ = std::move(lock);
      return std::nullopt;
    }
    if (std::chrono::steady_clock::now() > give_up) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

void SettleCacheEntry::store(const SavedState& s) {
  write_saved_state(file_, s);
  held_.reset();
}

}  // namespace shaker
