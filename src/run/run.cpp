#include "run/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "contact/contact_law.h"
#include "observe/observer.h"
#include "util/atomic_write.h"
#include "run/measure_loop.h"
#include "run/progress.h"
#include "util/build_info.h"
#include "util/host_info.h"
#include "util/spec_error.h"

namespace shaker {

double settled_surface_height(const ParticleState& s, double floor_y, double width, double d_mean) {
  const double bin = 2 * d_mean;
  const int nb = std::max(1, static_cast<int>(width / bin));
  std::vector<double> top(static_cast<std::size_t>(nb), -INFINITY);
  for (std::size_t i = 0; i < s.size(); ++i) {
    int b = std::clamp(static_cast<int>(s.x[i] / width * nb), 0, nb - 1);
    top[static_cast<std::size_t>(b)] = std::max(top[static_cast<std::size_t>(b)], s.y[i] + 0.5 * s.d[i] - floor_y);
  }
  std::vector<double> v;
  for (double t : top)
    if (std::isfinite(t)) v.push_back(t);
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

namespace {

double kinetic_energy(const ParticleState& s) {
  double ke = 0;
  for (std::size_t i = 0; i < s.size(); ++i) ke += 0.5 * s.m[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
  return ke;
}

/// FNV-1a over the bytes of the final state: equal hashes = bitwise identical runs.
std::string state_hash(const ParticleState& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.omega})
    for (double x : *v) {
      unsigned char b[sizeof x];
      std::memcpy(b, &x, sizeof x);
      for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

using Files = std::vector<std::pair<std::string, std::string>>;

/// One complete run (settle, warm up, measure); the record and the observers' files are returned,
/// not written.
RunOutcome run_once(const Scene& scene, const BackendEntry& entry, const RunOptions& opt, Files& files) {
  auto wall_start = std::chrono::steady_clock::now();
  nlohmann::json host = host_info();
  std::unique_ptr<Backend> backend = entry.create(scene, opt.threads);  // may throw SpecError
  // Nothing is written before the backend accepted the scene; a stale record is removed so that an
  // interrupted rerun cannot leave an old result.json looking current.
  std::filesystem::create_directories(opt.out_dir);
  std::filesystem::remove(opt.out_dir / "result.json");

  auto observers = make_observers(scene);
  const double dt = backend->dt();
  const bool vibrated = scene.vibration.active();
  const double period = vibrated ? 1.0 / scene.vibration.frequency : 0;
  const long spc = vibrated ? std::lround(period / dt) : 0;
  const double d = scene.particles.d_mean();

  ParticleState state;
  backend->read_state(state);
  double bed_mass = 0;
  for (double m : state.m) bed_mass += m;
  const int n = static_cast<int>(state.size());
  const double mgd = bed_mass / std::max(1, n) * scene.gravity * d;

  // Plan the step budget for progress: settling is bounded by max_time.
  const bool settle = scene.container.present && scene.run.settle_enabled;
  const long settle_max = settle ? std::lround(scene.run.settle.max_time / dt) : 0;
  const long warm = vibrated ? scene.run.warmup_cycles * spc : 0;
  const long measure = vibrated ? scene.run.measure_cycles * spc : std::lround(scene.run.duration / dt);
  Progress progress(opt.label.empty() ? "run" : opt.label, settle_max + warm + measure, opt.quiet);

  std::string status = "ok";
  nlohmann::json settle_info;
  auto failed = [&]() { return backend->failure() != nullptr; };

  // 1. Settling in a still container.
  long settle_steps = 0;
  bool settled = !settle;
  if (settle) {
    const long check = std::max(1L, std::lround(scene.run.settle.check_interval / dt));
    const long min_steps = std::lround(scene.run.settle.min_time / dt);
    double ke_pp = 0;
    while (settle_steps < settle_max && !failed()) {
      settle_steps += backend->advance(std::min(check - settle_steps % check, settle_max - settle_steps));
      if (settle_steps % check == 0) {
        backend->read_state(state);
        ke_pp = kinetic_energy(state) / std::max(1, n);
        progress.update(settle_steps, "settling");
        if (settle_steps >= min_steps && ke_pp < scene.run.settle.ke_per_particle_over_mgd * mgd) {
          settled = true;
          break;
        }
      }
    }
    settle_info = {{"time_s", settle_steps * dt},
                   {"settled", settled},
                   {"ke_per_particle_over_mgd", mgd > 0 ? ke_pp / mgd : 0},
                   {"criterion", scene.run.settle.ke_per_particle_over_mgd}};
    if (!settled && !failed()) status = "unsettled";
  }
  backend->read_state(state);
  const ContainerState c0 = backend->container();
  const double settled_height = scene.container.present ? settled_surface_height(state, c0.y, scene.container.width, d) : 0;

  // 2. Warm-up cycles.
  long done = settle_max;
  if (vibrated && !failed()) {
    backend->start_vibration();
    for (long s = 0; s < warm && !failed(); s += 1024) {
      progress.update(done + s, "warm-up");
      backend->advance(std::min(1024L, warm - s));
    }
  }
  done += warm;

  // 3. Measurement with observers.
  RunContext ctx = make_run_context(scene, *backend, spc, settled_height);
  ctx.out_dir = opt.out_dir;
  for (auto& o : observers) o->begin(ctx);
  if (vibrated) {
    struct Tick { Progress* p; long done, spc, cycles; } tick{&progress, done, spc, scene.run.measure_cycles};
    MeasureLoop loop(*backend, observers, spc);
    loop.run(scene.run.measure_cycles, nullptr,
             [](void* u, long c) {
               auto* t = static_cast<Tick*>(u);
               t->p->update(t->done + (c + 1) * t->spc, "measuring", c + 1, t->cycles);
             },
             &tick);
  } else {
    for (long s = 0; s < measure && !failed(); s += 1024) {
      progress.update(done + s, "running");
      backend->advance(std::min(1024L, measure - s));
    }
  }
  progress.finish();

  // 4. The record.
  nlohmann::json obs = nlohmann::json::object();
  for (auto& o : observers) {
    obs[o->name()] = o->finish();
    if (o->status() != "ok" && status == "ok") status = o->status();
    for (auto& f : o->files()) files.push_back(std::move(f));
  }
  RunOutcome out;
  if (const NumericalFailure* f = backend->failure()) {
    status = "unstable";
    out.exit_code = 3;
    out.result["failure"] = f->to_json();
  }
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  backend->read_state(state);
  nlohmann::json& r = out.result;
  r["schema_version"] = 1;
  r["status"] = status;
  r["backend"] = entry.name;
  r["contact_model"] = backend->active().value("contact_model", scene.contact_model);
  r["spec"] = {{"source", scene.source}, {"resolved", entry.describe(scene)}};
  r["ignored_fields"] = entry.ignored_fields(scene);
  r["active"] = backend->active();
  nlohmann::json names = nlohmann::json::array();
  for (auto& o : observers) names.push_back(o->name());
  r["active"]["observers"] = names;
  r["seed"] = scene.seed;
  r["threads"] = opt.threads;
  r["version"] = git_describe();
  r["build"] = SHAKER_BUILD_FLAGS;
  r["host"] = host;
  r["wall_time_s"] = wall;
  r["steps"] = backend->steps_taken();
  r["particles"] = n;
  r["ns_per_particle_step"] = backend->steps_taken() > 0 && n > 0 ? wall * 1e9 / (static_cast<double>(backend->steps_taken()) * n) : 0;
  r["dt_s"] = dt;
  r["steps_per_cycle"] = spc;
  r["settle"] = settle_info;
  r["settled_height_m"] = settled_height;
  r["settled_height_over_d"] = settled_height / d;
  r["bed_mass_kg"] = bed_mass;
  r["observables"] = obs;
  r["final_state_hash"] = state_hash(state);
  if (n <= 64) {
    r["final_state"] = {{"t", backend->time()}, {"x", state.x}, {"y", state.y}, {"vx", state.vx},
                        {"vy", state.vy},       {"omega", state.omega}};
  }
  out.status = status;
  return out;
}

/// The value at a dotted path of the record and its 95 % interval (the sibling ci95.<leaf>).
struct PathReading {
  bool exists = false;
  double value = 0, lo = 0, hi = 0;
  bool has_interval = false;
};

PathReading read_path(const nlohmann::json& r, const std::string& path) {
  PathReading out;
  const nlohmann::json* parent = &r;
  std::size_t start = 0;
  std::string leaf;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (dot == std::string::npos) {
      leaf = key;
      break;
    }
    if (!parent->is_object() || !parent->contains(key)) return out;
    parent = &(*parent)[key];
    start = dot + 1;
  }
  if (!parent->is_object() || !parent->contains(leaf)) return out;
  out.exists = true;
  const nlohmann::json& v = (*parent)[leaf];
  if (!v.is_number()) return out;
  out.value = v.get<double>();
  if (parent->contains("ci95") && (*parent)["ci95"].contains(leaf)) {
    const nlohmann::json& ci = (*parent)["ci95"][leaf];
    if (ci.is_array() && ci.size() == 2 && ci[0].is_number() && ci[1].is_number())
      out.lo = ci[0].get<double>(), out.hi = ci[1].get<double>(), out.has_interval = true;
  }
  return out;
}

/// Whether every criterion of the rule holds for the record; `detail` gets one entry per criterion.
bool criteria_met(const nlohmann::json& r, const StopRule& rule, nlohmann::json& detail) {
  bool all = true;
  detail = nlohmann::json::object();
  for (const StopCriterion& c : rule.criteria) {
    const PathReading p = read_path(r, c.path);
    if (!p.exists)
      throw SpecError("/run/until/" + c.path, "no such value in this run's record (a value of the observable's block, "
                                              "e.g. observables.wall_shear.net_tangential_N)");
    const double half = p.has_interval ? 0.5 * (p.hi - p.lo) : std::numeric_limits<double>::quiet_NaN();
    const double limit = c.rel > 0 ? c.rel * std::abs(p.value) : c.abs;
    const bool met = p.has_interval && half <= limit;
    detail[c.path] = {{"value", p.value}, {"ci95_half_width", p.has_interval ? nlohmann::json(half) : nlohmann::json(nullptr)},
                      {"limit", limit}, {"met", met}};
    all = all && met;
  }
  return all;
}

void write_run(const RunOptions& opt, const Files& files, const nlohmann::json& result) {
  for (const auto& [file, text] : files) write_file_atomic(opt.out_dir / file, text);
  write_file_atomic(opt.out_dir / "result.json", result.dump(1));
}

}  // namespace

RunOutcome run_scene(const Scene& scene, const BackendEntry& entry, const RunOptions& opt) {
  Files files;
  if (!scene.run.until.active()) {
    RunOutcome out = run_once(scene, entry, opt, files);
    write_run(opt, files, out.result);
    return out;
  }
  // The stopping rule: rounds of measure_cycles, 2 x, 4 x, ... (capped at max_cycles), each a
  // complete run from the same seed, until every interval is tight enough.
  Scene s = scene;
  int cycles = scene.run.measure_cycles;
  nlohmann::json rounds = nlohmann::json::array();
  double machine_time = 0;
  RunOutcome out;
  std::string reason;
  for (int round = 1;; ++round) {
    s.run.measure_cycles = cycles;
    files.clear();
    RunOptions o = opt;
    o.label = (opt.label.empty() ? "run" : opt.label) + " (round " + std::to_string(round) + ", " + std::to_string(cycles) + " cycles)";
    out = run_once(s, entry, o, files);
    machine_time += out.result.value("wall_time_s", 0.0);
    nlohmann::json detail;
    // A numerical failure ends the rule; a warning status (suspect, unsettled) is reported and the
    // intervals are still judged.
    const bool failed = out.exit_code != 0;
    const bool met = !failed && criteria_met(out.result, scene.run.until, detail);
    rounds.push_back({{"measure_cycles", cycles}, {"criteria", detail}, {"status", out.status}});
    if (failed) reason = "the round failed (status " + out.status + ")";
    else if (met) reason = "every interval met its limit";
    else if (cycles >= scene.run.until.max_cycles) reason = "max_cycles reached with an interval above its limit";
    if (!reason.empty()) break;
    cycles = static_cast<int>(std::min<long long>(2LL * cycles, scene.run.until.max_cycles));
  }
  out.result["stopping"] = {{"reason", reason},
                            {"measure_cycles", cycles},
                            {"met", reason == "every interval met its limit"},
                            {"rounds", rounds},
                            {"machine_time_s", machine_time}};
  write_run(opt, files, out.result);
  return out;
}

}  // namespace shaker
