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
#include "run/run_state.h"
#include "scene/scene_json.h"
#include "util/state_archive.h"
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
  std::string bytes;
  for (const auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.omega})
    bytes.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(double));
  return text_hash(bytes);
}

using Files = std::vector<std::pair<std::string, std::string>>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// A checkpoint whose observers' part cannot be restored (damaged, or its frames' files changed
/// since): found after the bed was restored, so the run starts again without the checkpoint.
struct UnreadableObserverState : StateError {
  using StateError::StateError;
};

/// Where a run stands: what it has done, so far as a checkpoint must say it.
enum class Stage { Begin, Settled, WarmingUp, Measuring };

Stage stage_of(const std::string& phase) {
  if (phase == "settled") return Stage::Settled;
  if (phase == "warm-up") return Stage::WarmingUp;
  if (phase == "measuring") return Stage::Measuring;
  throw StateError("checkpoint: unknown phase \"" + phase + "\"");
}

/// One complete run (settle, warm up, measure); the record and the observers' files are returned,
/// not written. It starts from its own checkpoint when out_dir has one, else from `warmed` (an
/// earlier round's bed at the end of warm-up), else from the settle cache, else from the beginning;
/// `warmed_out`, when given, gets the bed at the end of warm-up.
RunOutcome run_once(const Scene& scene, const BackendEntry& entry, const RunOptions& opt, Files& files,
                    const std::filesystem::path& checkpoint_file, const SavedState* warmed,
                    std::optional<SavedState>* warmed_out) {
  auto wall_start = std::chrono::steady_clock::now();
  nlohmann::json host = host_info();
  std::unique_ptr<Backend> backend = entry.create(scene, opt.threads);  // may throw SpecError
  // Nothing is written before the backend accepted the scene; a stale record is removed so that an
  // interrupted rerun cannot leave an old result.json looking current.
  std::filesystem::create_directories(opt.out_dir);
  std::filesystem::remove(opt.out_dir / "result.json");

  auto observers = make_observers(scene);
  // From the first step, so that the first measured frame has the forces of the step before it.
  if (std::any_of(observers.begin(), observers.end(), [](auto& o) { return o->needs_wall_tangential(); }))
    backend->report_wall_tangential(true);  // (again on a backend made afresh after a damaged state)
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
  const long every = vibrated ? std::max(0L, opt.checkpoint_every) : 0;
  Progress progress(opt.label.empty() ? "run" : opt.label, settle_max + warm + measure, opt.quiet);

  std::string status = "ok";
  nlohmann::json settle_info, restart_info;
  auto failed = [&]() { return backend->failure() != nullptr; };

  // 0. Where the run starts.
  Stage stage = Stage::Begin;
  double settled_height = 0, elapsed_before = 0;
  long warm_done = 0, cycles_done = 0;
  bool shaking = false;  // the container's clock has started
  nlohmann::json observer_states;
  const std::string key = checkpoint_key(scene, entry.name);
  const bool wall_tangential = std::any_of(observers.begin(), observers.end(), [](auto& o) { return o->needs_wall_tangential(); });
  bool dropped = false;  // a checkpoint or cache entry that could not be restored
  auto restore = [&](const SavedState& s, const std::string& from) {
    RestoreOutcome r;
    try {
      r = s.backend == backend->name() ? backend->restore_state(s.backend_state)
                                       : RestoreOutcome{false, "saved by the " + s.backend + " backend: the " + backend->name() +
                                                                   " backend starts from its particles alone"};
    } catch (const StateError& e) {
      // A damaged state: a bed from the spec is the user's error; a damaged checkpoint or cache
      // entry is dropped and the run starts afresh on a new backend.
      if (from.rfind("state file", 0) == 0) throw SpecError("/particles/from_state", e.what());
      backend = entry.create(scene, opt.threads);
      if (wall_tangential) backend->report_wall_tangential(true);
      restart_info = {{"from", nullptr}, {"dropped", from}, {"note", e.what()}};
      dropped = true;
      return RestoreOutcome{false, e.what()};
    }
    restart_info = {{"from", from}, {"phase", s.phase}, {"exact", r.exact}};
    if (!r.note.empty()) restart_info["note"] = r.note;
    return r;
  };
  std::optional<SavedState> resume;
  if (std::error_code ec; std::filesystem::exists(checkpoint_file, ec)) {
    try {
      SavedState s = read_saved_state(checkpoint_file);
      if (s.backend == entry.name && s.run.value("key", "") == key) resume = std::move(s);
    } catch (const std::exception&) {  // damaged or of another version: started afresh and overwritten
    }
  }
  std::optional<SettleCacheEntry> cache;
  if (resume) {
    restore(*resume, "checkpoint");
    if (dropped) resume.reset();
  }
  if (resume) {
    stage = stage_of(resume->phase);
    settle_info = resume->settle, settled_height = resume->settled_height;
    warm_done = resume->run.value("warm_done", 0L), cycles_done = resume->run.value("cycles_done", 0L);
    elapsed_before = resume->run.value("elapsed_s", 0.0);
    observer_states = resume->run.value("observers", nlohmann::json::object());
    status = resume->run.value("status", std::string("ok"));
    shaking = stage != Stage::Settled;
  } else if (warmed && restore(*warmed, "the first round's warm-up").exact) {
    stage = Stage::Measuring;
    settle_info = warmed->settle, settled_height = warmed->settled_height;
    warm_done = warm, shaking = true;
    status = warmed->run.value("status", std::string("ok"));
  } else if (scene.restart) {
    const SavedState& s = *scene.restart;
    const RestoreOutcome r = restore(s, "state file " + scene.particles.from_state);
    // The clock goes on only where the backend restored it; a bed that had settled is not settled again.
    shaking = r.exact && s.phase != "settled";
    if (s.settle.is_object() && s.settle.value("settled", false)) {
      stage = Stage::Settled;
      settle_info = s.settle;
      settle_info["from_state"] = scene.particles.from_state;
      backend->read_state(state);
      settled_height = scene.container.present ? settled_surface_height(state, backend->container().y, scene.container.width, d) : 0;
    }
  } else if (settle && !opt.settle_cache.empty() && entry.exact_restart) {
    cache.emplace(opt.settle_cache, settle_cache_key(scene, entry.name, dt));
    if (std::optional<SavedState> s = cache->find()) {
      if (restore(*s, "settle cache").exact) {
        stage = Stage::Settled;
        settle_info = s->settle, settled_height = s->settled_height;
        restart_info["settle_wall_time_s"] = s->run.value("settle_wall_s", 0.0);
        if (!settle_info.value("settled", true)) status = "unsettled";
      } else if (!dropped) {
        restart_info = nullptr;  // the cache's key and the backend's disagree: settle here (no cache entry is trusted)
      }
    }
  }
  const long steps_at_start = backend->steps_taken();
  if (stage != Stage::Begin) progress.start_at(settle_max + warm_done + cycles_done * spc);

  int checkpoints = 0;
  auto capture = [&](const char* phase) {
    SavedState s = capture_state(*backend, scene, phase);
    s.settle = settle_info, s.settled_height = settled_height;
    return s;
  };
  auto checkpoint = [&](const char* phase) {
    SavedState s = capture(phase);
    nlohmann::json obs = nlohmann::json::object();
    if (std::string(phase) == "measuring")
      for (auto& o : observers) {
        StateArchive a;
        o->persist(a);
        obs[o->name()] = a.take();
      }
    s.run = {{"key", key}, {"warm_done", warm_done}, {"cycles_done", cycles_done}, {"status", status},
             {"elapsed_s", elapsed_before + seconds_since(wall_start)}, {"observers", obs}};
    write_saved_state(checkpoint_file, s);
    if (opt.interrupt_after_checkpoints > 0 && ++checkpoints >= opt.interrupt_after_checkpoints)
      throw RunInterrupted("stopped after checkpoint " + std::to_string(checkpoints) + " (" + phase + ")");
  };

  // 1. Settling in a still container.
  long settle_steps = 0;
  if (stage == Stage::Begin) {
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
    settled_height = scene.container.present ? settled_surface_height(state, c0.y, scene.container.width, d) : 0;
    stage = Stage::Settled;
    if (!failed() && settle) {
      SavedState s = capture("settled");
      s.run = {{"settle_wall_s", seconds_since(wall_start)}};
      if (cache) cache->store(s);
      if (opt.save_settled) write_saved_state(opt.out_dir / "settled.state", s);
    }
    if (!failed() && every > 0) checkpoint("settled");
  } else if (stage == Stage::Settled && opt.save_settled && !failed()) {
    write_saved_state(opt.out_dir / "settled.state", capture("settled"));
  }

  // 2. Warm-up cycles.
  long done = settle_max;
  if (vibrated && !failed() && stage != Stage::Measuring) {
    if (!shaking) backend->start_vibration(), shaking = true;
    stage = Stage::WarmingUp;
    const long chunk = every > 0 ? every * spc : 1024;
    while (warm_done < warm && !failed()) {
      progress.update(done + warm_done, "warm-up");
      warm_done += backend->advance(std::min(chunk - warm_done % chunk, warm - warm_done));
      if (every > 0 && warm_done < warm && warm_done % chunk == 0 && !failed()) checkpoint("warm-up");
    }
  }
  done += warm;
  if (warmed_out && vibrated && !failed() && stage == Stage::WarmingUp) {
    *warmed_out = capture("warm-up");
    (*warmed_out)->run = {{"status", status}};
  }

  // 3. Measurement with observers.
  RunContext ctx = make_run_context(scene, *backend, spc, settled_height);
  ctx.out_dir = opt.out_dir;
  ctx.resuming = resume && stage == Stage::Measuring;
  for (auto& o : observers) o->begin(ctx);
  if (ctx.resuming) {
    try {
      for (auto& o : observers) {
        if (!observer_states.contains(o->name())) throw StateError("checkpoint: no state of the observer " + o->name());
        StateArchive a(observer_states[o->name()], "checkpoint: observer " + o->name());
        o->persist(a);
      }
    } catch (const StateError& e) {
      throw UnreadableObserverState(e.what());
    }
  }
  if (vibrated) {
    if (stage == Stage::WarmingUp && every > 0 && !failed()) {
      stage = Stage::Measuring;
      checkpoint("measuring");
    }
    struct Tick {
      Progress* p;
      long done, spc, cycles, every;
      long* cycles_done;
      std::function<void()> checkpoint;
    } tick{&progress, done, spc, scene.run.measure_cycles, every, &cycles_done, [&] { checkpoint("measuring"); }};
    MeasureLoop loop(*backend, observers, spc);
    loop.run(scene.run.measure_cycles, nullptr,
             [](void* u, long c) {
               auto* t = static_cast<Tick*>(u);
               *t->cycles_done = c + 1;
               t->p->update(t->done + (c + 1) * t->spc, "measuring", c + 1, t->cycles);
               if (t->every > 0 && (c + 1) % t->every == 0 && c + 1 < t->cycles) t->checkpoint();
             },
             &tick, cycles_done);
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
  const double wall_here = seconds_since(wall_start);
  const double wall = elapsed_before + wall_here;
  backend->read_state(state);
  if (opt.save_final && !failed()) write_saved_state(opt.out_dir / "final.state", capture("final"));
  const long steps_here = backend->steps_taken() - steps_at_start;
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
  // The speed of what this process ran (a run from a checkpoint or the settle cache ran less).
  r["ns_per_particle_step"] = steps_here > 0 && n > 0 ? wall_here * 1e9 / (static_cast<double>(steps_here) * n) : 0;
  r["dt_s"] = dt;
  r["steps_per_cycle"] = spc;
  r["settle"] = settle_info;
  if (!restart_info.is_null()) r["restart"] = restart_info;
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

/// run_once, and once more without the checkpoint when its observers' part cannot be restored
/// (the record says which checkpoint was dropped and why, as for a damaged backend part).
RunOutcome run_once_or_afresh(const Scene& scene, const BackendEntry& entry, const RunOptions& opt, Files& files,
                              const std::filesystem::path& checkpoint_file, const SavedState* warmed,
                              std::optional<SavedState>* warmed_out) {
  try {
    return run_once(scene, entry, opt, files, checkpoint_file, warmed, warmed_out);
  } catch (const UnreadableObserverState& e) {
    std::error_code ec;
    std::filesystem::remove(checkpoint_file, ec);
    files.clear();
    RunOutcome out = run_once(scene, entry, opt, files, checkpoint_file, warmed, warmed_out);
    out.result["restart"] = {{"from", nullptr}, {"dropped", "checkpoint"}, {"note", e.what()}};
    return out;
  }
}

void write_run(const RunOptions& opt, const Files& files, const nlohmann::json& result) {
  for (const auto& [file, text] : files) write_file_atomic(opt.out_dir / file, text);
  write_file_atomic(opt.out_dir / "result.json", result.dump(1));
}

}  // namespace

RunOutcome run_scene(const Scene& scene, const BackendEntry& entry, const RunOptions& opt) {
  Files files;
  if (!scene.run.until.active()) {
    const std::filesystem::path checkpoint = opt.out_dir / "checkpoint.state";
    RunOutcome out = run_once_or_afresh(scene, entry, opt, files, checkpoint, nullptr, nullptr);
    write_run(opt, files, out.result);
    std::error_code ec;
    std::filesystem::remove(checkpoint, ec);
    return out;
  }
  // The stopping rule: rounds of measure_cycles, g x, g^2 x, ... (g = growth, capped at max_cycles), each a
  // complete run from the same seed, until every interval is tight enough. Every round settles and
  // warms up the same bed: with an exact restart the later rounds start from the first round's bed
  // at the end of warm-up (the same bits, less time). A round that ended is noted in
  // out_dir/rounds.json, so a killed rule goes on from its last round's checkpoint.
  Scene s = scene;
  int cycles = scene.run.measure_cycles;
  nlohmann::json rounds = nlohmann::json::array();
  double machine_time = 0;
  RunOutcome out;
  std::string reason;
  std::optional<SavedState> warmed;
  const std::filesystem::path rounds_file = opt.out_dir / "rounds.json";
  nlohmann::json finished = nlohmann::json::object();  // checkpoint key of a round -> its outcome
  if (std::error_code ec; std::filesystem::exists(rounds_file, ec)) {
    try {
      finished = load_json_file(rounds_file.string());
    } catch (const std::exception&) {  // a damaged note: the rounds run again
    }
    if (!finished.is_object()) finished = nlohmann::json::object();
  }
  std::vector<std::filesystem::path> checkpoints;
  for (int round = 1;; ++round) {
    s.run.measure_cycles = cycles;
    const std::string key = checkpoint_key(s, entry.name);
    nlohmann::json detail;
    bool failed = false, met = false;
    double round_time = 0;
    const auto note = finished.find(key);
    const bool noted = note != finished.end() && note->is_object() && note->contains("criteria") &&
                       note->value("status", nlohmann::json()).is_string() &&
                       note->value("failed", nlohmann::json()).is_boolean() &&
                       note->value("met", nlohmann::json()).is_boolean() &&
                       note->value("wall_time_s", nlohmann::json()).is_number();
    if (noted) {  // a round that ended before the rule was killed (never the last)
      const nlohmann::json& f = *note;
      detail = f["criteria"], out.status = f["status"], failed = f["failed"], met = f["met"];
      round_time = f.value("wall_time_s", 0.0);
    } else {
      files.clear();
      RunOptions o = opt;
      o.label = (opt.label.empty() ? "run" : opt.label) + " (round " + std::to_string(round) + ", " + std::to_string(cycles) + " cycles)";
      checkpoints.push_back(opt.out_dir / ("checkpoint-" + std::to_string(cycles) + ".state"));
      out = run_once_or_afresh(s, entry, o, files, checkpoints.back(), warmed ? &*warmed : nullptr,
                     entry.exact_restart && !warmed ? &warmed : nullptr);
      round_time = out.result.value("wall_time_s", 0.0);
      // A numerical failure ends the rule; a warning status (suspect, unsettled) is reported and the
      // intervals are still judged.
      failed = out.exit_code != 0;
      met = !failed && criteria_met(out.result, scene.run.until, detail);
    }
    machine_time += round_time;
    rounds.push_back({{"measure_cycles", cycles}, {"criteria", detail}, {"status", out.status}});
    if (noted) rounds.back()["from_rounds_note"] = true;  // ended in an earlier process, not run again
    if (failed) reason = "the round failed (status " + out.status + ")";
    else if (met) reason = "every interval met its limit";
    else if (cycles >= scene.run.until.max_cycles) reason = "max_cycles reached with an interval above its limit";
    if (!reason.empty()) break;
    finished[key] = {{"criteria", detail}, {"status", out.status}, {"failed", failed}, {"met", met},
                     {"wall_time_s", round_time}};
    write_file_atomic(rounds_file, finished.dump(1) + "\n");
    cycles = static_cast<int>(std::min<long long>(static_cast<long long>(scene.run.until.growth) * cycles, scene.run.until.max_cycles));
  }
  out.result["stopping"] = {{"reason", reason},
                            {"measure_cycles", cycles},
                            {"met", reason == "every interval met its limit"},
                            {"rounds", rounds},
                            {"machine_time_s", machine_time}};
  write_run(opt, files, out.result);
  std::error_code ec;
  for (const auto& c : checkpoints) std::filesystem::remove(c, ec);
  std::filesystem::remove(rounds_file, ec);
  return out;
}

}  // namespace shaker
