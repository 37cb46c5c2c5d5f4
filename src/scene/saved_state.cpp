#include "scene/saved_state.h"

#include <fstream>

#include "util/atomic_write.h"
#include "util/state_archive.h"

namespace shaker {

namespace {

constexpr const char* kFormat = "shaker-state";
/// About 4 kB a particle at most (arrays, list, springs): 16 GiB is a bed of millions.
constexpr std::uintmax_t kMaxStateBytes = std::uintmax_t{16} << 30;

/// The particles as six arrays (exact bytes), spawn order.
void persist_particles(StateArchive& a, std::vector<ParticleInit>& p) {
  std::vector<double> x, y, d, vx, vy, w;
  if (a.saving())
    for (const auto& q : p) x.push_back(q.x), y.push_back(q.y), d.push_back(q.d), vx.push_back(q.vx), vy.push_back(q.vy), w.push_back(q.omega);
  a("x", x), a("y", y), a("d", d), a("vx", vx), a("vy", vy), a("omega", w);
  if (a.saving()) return;
  const std::size_t n = x.size();
  for (auto* v : {&y, &d, &vx, &vy, &w})
    if (v->size() != n) throw StateError("state file: particle arrays of different lengths");
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = {x[i], y[i], d[i], vx[i], vy[i], w[i]};
}

void persist(StateArchive& a, SavedState& s) {
  a("backend", s.backend), a("phase", s.phase), a("t", s.t), a("steps", s.steps);
  a("container_y", s.container_y), a("container_vy", s.container_vy);
  a.nest("particles", [&](StateArchive& p) { persist_particles(p, s.particles); });
  a("d_mean", s.d_mean);
  a("settle", s.settle), a("settled_height", s.settled_height);
  a("backend_state", s.backend_state), a("run", s.run), a("spec_summary", s.spec_summary);
}

}  // namespace

void write_saved_state(const std::filesystem::path& file, const SavedState& s) {
  StateArchive a;
  std::string format = kFormat;
  int version = SavedState::kVersion;
  std::string endian = "little";
  a("format", format), a("version", version), a("byte_order", endian);
  persist(a, const_cast<SavedState&>(s));  // persist only reads when saving
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(a.json());
  write_file_atomic(file, std::string(bytes.begin(), bytes.end()));
}

SavedState read_saved_state(const std::filesystem::path& file) {
  const std::string where = "state file " + file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw StateError(where + ": is a directory");
  // A device or a pipe could be read forever (/dev/zero) or block (/dev/stdin).
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec))
    throw StateError(where + ": not a regular file");
  if (std::filesystem::exists(file, ec) && std::filesystem::file_size(file, ec) > kMaxStateBytes)
    throw StateError(where + ": larger than " + std::to_string(kMaxStateBytes >> 30) + " GiB, the most a state file may be");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StateError(where + ": cannot be read (no such file?)");
  // The size the file system states, no more: a file that never ends (/proc/kmsg) reads as empty.
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::filesystem::file_size(file, ec)));
  if (ec) throw StateError(where + ": cannot be read: " + ec.message());
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  nlohmann::json j = nlohmann::json::from_cbor(bytes, true, false, nlohmann::json::cbor_tag_handler_t::store);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != kFormat)
    throw StateError(where + ": not a shaker state file");
  if (j.value("version", 0) != SavedState::kVersion)
    throw StateError(where + ": version " + j.value("version", nlohmann::json(0)).dump() + ", this build reads version " +
                     std::to_string(SavedState::kVersion));
  if (j.value("byte_order", "") != "little") throw StateError(where + ": written on a machine of another byte order");
  SavedState s;
  StateArchive a(std::move(j), where);
  persist(a, s);
  return s;
}

}  // namespace shaker
