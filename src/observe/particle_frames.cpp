#include "observe/particle_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unordered_map>

#include "observe/frame_files.h"
#include "scene/side_wall_frame.h"
#include "util/atomic_write.h"

namespace shaker {
namespace {

// Contacts of each disc (touching discs and walls) and a mask of the walls it touches (1 floor,
// 2 left, 4 right), from the positions alone: a cell grid of the largest diameter.
void contacts_of(const ParticleState& s, const Scene& scene, double yc, std::vector<std::int32_t>& count,
                 std::vector<std::int32_t>& walls) {
  const std::size_t n = s.size();
  count.assign(n, 0), walls.assign(n, 0);
  double dmax = 0;
  for (double d : s.d) dmax = std::max(dmax, d);
  if (n == 0 || !(dmax > 0)) return;
  auto key = [&](double x, double y) {
    return (static_cast<long long>(std::floor(y / dmax)) << 32) ^ (static_cast<long long>(std::floor(x / dmax)) & 0xffffffffLL);
  };
  // A disc far outside any grid (a blown-up state between guard checks) has no contacts: its cell
  // index would not fit an integer.
  auto gridded = [&](std::size_t i) { return std::abs(s.x[i] / dmax) < 1e15 && std::abs(s.y[i] / dmax) < 1e15; };
  std::unordered_map<long long, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < n; ++i)
    if (gridded(i)) cells[key(s.x[i], s.y[i])].push_back(i);
  for (std::size_t i = 0; i < n; ++i) {
    if (!gridded(i)) continue;
    const long long cx = static_cast<long long>(std::floor(s.x[i] / dmax)), cy = static_cast<long long>(std::floor(s.y[i] / dmax));
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        auto it = cells.find(((cy + dy) << 32) ^ ((cx + dx) & 0xffffffffLL));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second) {
          if (j <= i) continue;
          const double rx = s.x[j] - s.x[i], ry = s.y[j] - s.y[i], rr = 0.5 * (s.d[i] + s.d[j]);
          if (rx * rx + ry * ry < rr * rr) ++count[i], ++count[j];
        }
      }
  }
  const ContainerSpec& c = scene.container;
  if (!c.present) return;
  const SideWallFrame left = side_wall_frame(c, true), right = side_wall_frame(c, false);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 0.5 * s.d[i], y = s.y[i] - yc;
    if (c.floor && y < r) walls[i] |= 1;
    if (y < c.wall_height && c.left && left.distance(s.x[i], y) < r) walls[i] |= 2;
    if (y < c.wall_height && c.right && right.distance(s.x[i], y) < r) walls[i] |= 4;
    count[i] += (walls[i] & 1) + ((walls[i] >> 1) & 1) + ((walls[i] >> 2) & 1);
  }
}

std::string numbered(const char* stem, long k, const char* ext) {
  char b[64];
  std::snprintf(b, sizeof b, "%s_%06ld.%s", stem, k, ext);
  return b;
}

}  // namespace

void ParticleFrames::begin(const RunContext& ctx) {
  ctx_ = ctx;
  spec_ = ctx.scene->frames;
  spc_ = ctx.steps_per_cycle;
  per_cycle_ = spc_ > 0 ? spec_.per_cycle : 0;
  last_cycle_ = spec_.last_cycle < 0 ? ctx.measure_cycles - 1 : std::min<long>(spec_.last_cycle, ctx.measure_cycles - 1);
  dir_ = ctx.out_dir / "frames";
  if (spec_.lammps) dump_tmp_ = (dir_ / ".frames.lammpstrj.tmp").string();
  if (ctx.resuming) return;  // persist() keeps the frames the checkpoint had
  // Frames of an earlier run in this directory would mix with these: start empty.
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
  if (spec_.lammps) std::ofstream(dump_tmp_, std::ios::trunc);
}

ParticleFrames::~ParticleFrames() {
  if (finished_ || checkpointed_ || dump_tmp_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(dump_tmp_, ec);
}

void ParticleFrames::persist(StateArchive& a) {
  checkpointed_ = true;  // the dump belongs to a checkpoint now: a continued run appends to it
  std::vector<double> tp, tc;
  for (const auto& [t, name] : particles_) tp.push_back(t);
  for (const auto& [t, name] : container_) tc.push_back(t);
  long dump_bytes = 0;
  std::error_code ec;
  if (a.saving() && spec_.lammps) dump_bytes = static_cast<long>(std::filesystem::file_size(dump_tmp_, ec));
  a("frames", frames_), a("particle_times", tp), a("container_times", tc), a("dump_bytes", dump_bytes);
  if (a.saving()) return;
  particles_.clear(), container_.clear();
  for (std::size_t k = 0; k < tp.size(); ++k) particles_.emplace_back(tp[k], numbered("particles", static_cast<long>(k), "vtp"));
  for (std::size_t k = 0; k < tc.size(); ++k) container_.emplace_back(tc[k], numbered("container", static_cast<long>(k), "vtp"));
  // The killed run may have written frames after its checkpoint: they are written again.
  std::filesystem::create_directories(dir_);
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    const std::string f = e.path().filename().string();
    long k = -1;
    if (std::sscanf(f.c_str(), "particles_%ld.vtp", &k) == 1 || std::sscanf(f.c_str(), "container_%ld.vtp", &k) == 1)
      if (k >= frames_) std::filesystem::remove(e.path());
  }
  if (spec_.lammps) {
    if (static_cast<long>(std::filesystem::file_size(dump_tmp_, ec)) < dump_bytes || ec)
      throw StateError("checkpoint: the LAMMPS dump " + dump_tmp_ + " is shorter than when the checkpoint was taken");
    std::filesystem::resize_file(dump_tmp_, static_cast<std::uintmax_t>(dump_bytes));
  }
}

void ParticleFrames::on_frame(const Frame& f) {
  // Frames from the start of the first cycle of the range to the end of its last (the phase-0
  // frame of the cycle after it).
  if (f.cycle < spec_.first_cycle || f.cycle > last_cycle_ + 1) return;
  if (f.cycle == last_cycle_ + 1 && f.step_in_cycle != 0) return;
  write_frame(f);
}

void ParticleFrames::write_frame(const Frame& f) {
  const ParticleState& s = *f.state;
  const Scene& scene = *ctx_.scene;
  const std::size_t n = s.size();
  std::vector<std::int32_t> id(n), contacts, walls;
  std::vector<double> radius(n), vel(3 * n), ox(n);
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = static_cast<std::int32_t>(i);
    radius[i] = 0.5 * s.d[i];
    vel[3 * i] = s.vx[i], vel[3 * i + 1] = s.vy[i], vel[3 * i + 2] = 0;
  }
  contacts_of(s, scene, f.container.y, contacts, walls);
  wall_force_known_ = s.wall_tangential.size() == n;
  // The backend's own tangential side-wall force; zero where it cannot tell (noted in the record).
  const std::vector<double> wall_force = s.wall_tangential.size() == n ? s.wall_tangential : std::vector<double>(n, 0.0);
  const long k = frames_++;
  const long step = f.cycle * spc_ + f.step_in_cycle;
  if (spec_.vtp) {
    const std::string pf = numbered("particles", k, "vtp");
    write_file_atomic(dir_ / pf, vtp_polydata(s.x, s.y,
                                              {{"id", 1, {}, id},
                                               {"radius", 1, radius, {}},
                                               {"velocity", 3, vel, {}},
                                               {"spin", 1, s.omega, {}},
                                               {"contacts", 1, {}, contacts},
                                               {"walls_touched", 1, {}, walls},
                                               {"wall_tangential_force", 1, wall_force, {}}}));
    particles_.emplace_back(f.t, pf);
    const ContainerSpec& c = scene.container;
    if (c.present) {
      const double yc = f.container.y, h = c.wall_height;
      const std::vector<double> cx = {left_face_x(c, h), 0.0, c.width, right_face_x(c, h)};
      const std::vector<double> cy = {yc + h, yc, yc, yc + h};
      std::vector<std::pair<int, int>> lines;
      if (c.left) lines.emplace_back(0, 1);
      if (c.floor) lines.emplace_back(1, 2);
      if (c.right) lines.emplace_back(2, 3);
      const std::string cf = numbered("container", k, "vtp");
      write_file_atomic(dir_ / cf, vtp_polydata(cx, cy, {{"container_vy", 1, std::vector<double>(4, f.container.vy), {}}}, lines));
      container_.emplace_back(f.t, cf);
    }
  }
  if (spec_.lammps) {
    const ContainerSpec& c = scene.container;
    double dmax = 0;
    for (double d : s.d) dmax = std::max(dmax, d);
    std::vector<double> box = {0, c.width, f.container.y, f.container.y + c.wall_height, dmax};
    if (c.present) box[0] = std::min(0.0, left_face_x(c, c.wall_height)), box[1] = std::max(c.width, right_face_x(c, c.wall_height));
    for (std::size_t i = 0; i < n; ++i) box[0] = std::min(box[0], s.x[i]), box[1] = std::max(box[1], s.x[i]),
                                        box[2] = std::min(box[2], s.y[i]), box[3] = std::max(box[3], s.y[i]);
    std::ofstream(dump_tmp_, std::ios::app) << lammps_dump_frame(step, box, id, radius, s.x, s.y, s.vx, s.vy, s.omega);
  }
}

nlohmann::json ParticleFrames::finish() {
  finished_ = true;
  nlohmann::json files = nlohmann::json::array();
  if (spec_.vtp && !particles_.empty()) {
    write_file_atomic(dir_ / "particles.pvd", pvd_collection(particles_));
    files.push_back("frames/particles.pvd");
    if (!container_.empty()) {
      write_file_atomic(dir_ / "container.pvd", pvd_collection(container_));
      files.push_back("frames/container.pvd");
    }
  }
  if (spec_.lammps && !dump_tmp_.empty()) {
    std::filesystem::rename(dump_tmp_, dir_ / "frames.lammpstrj");
    files.push_back("frames/frames.lammpstrj");
  }
  return {{"applicable", per_cycle_ > 0},
          {"frames", frames_},
          {"per_cycle", per_cycle_},
          {"cycles", {spec_.first_cycle, last_cycle_}},
          {"files", files},
          {"fields", {"id", "radius", "velocity", "spin", "contacts", "walls_touched (1 floor, 2 left, 4 right)",
                      "wall_tangential_force (N, along the side wall, up positive)"}},
          {"wall_tangential_force_from_backend", wall_force_known_}};
}

}  // namespace shaker
