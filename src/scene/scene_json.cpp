#include "scene/scene_json.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "contact/contact_model.h"
#include "scene/json_object.h"
#include "scene/packing.h"
#include "scene/saved_state.h"
#include "scene/side_wall_frame.h"
#include "scene/strict_json.h"
#include "scene/time_step_limits.h"
#include "util/spec_error.h"
#include "util/state_archive.h"

namespace shaker {

using nlohmann::json;

const std::vector<std::string>& backend_block_names() {
  static const std::vector<std::string> names = {"native", "box2d"};
  return names;
}

json load_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SpecError(path, "is a directory, not a spec file");
  std::ifstream in(path);
  if (!in) throw SpecError(path, "cannot open the spec file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  try {
    return parse_strict_json(text, path);
  } catch (const json::parse_error& e) {
    // nlohmann reports the byte offset; translate it to line:column for humans.
    std::size_t pos = std::min<std::size_t>(e.byte, text.size());
    int line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < pos; ++i) {
      if (text[i] == '\n') ++line, col = 1; else ++col;
    }
    throw SpecError(path, "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) +
                              ": " + e.what());
  }
}

void apply_override(json& spec, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SpecError("--set", "expected json.path=value, got \"" + quoted_excerpt(assignment) + "\"");
  if (std::size_t bad = invalid_utf8_at(assignment); bad != std::string::npos)
    throw SpecError("--set " + quoted_excerpt(assignment.substr(0, eq)),
                    "not valid UTF-8 (byte " + std::to_string(bad) + " of \"json.path=value\")");
  std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  json v;
  try {
    v = parse_strict_json(value, "--set " + quoted_excerpt(path));
  } catch (const json::parse_error&) {
    v = value;  // a bare word is a string
  }
  json* node = &spec;
  std::stringstream ps(path);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(ps, part, '.')) parts.push_back(part);
  if (parts.size() > static_cast<std::size_t>(kMaxJsonDepth))
    throw SpecError("--set " + quoted_excerpt(path), "a path of more than " + std::to_string(kMaxJsonDepth) +
                                                         " keys (the nesting limit of a spec)");
  // Keys that say the same thing in other units: setting one replaces the others, so that a sweep
  // over gamma works on a spec written with amplitude_over_d.
  static const std::vector<std::vector<std::string>> synonyms = {
      {"amplitude", "amplitude_over_d", "gamma"}, {"width", "width_over_d"},
      {"count", "bed_depth_over_d"},             {"wall_height", "wall_height_over_d"},
      {"dt", "fraction_of_contact_time"},        {"nu_n", "restitution"}};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (node->is_null()) *node = json::object();  // a section the spec left out
    if (!node->is_object()) throw SpecError("--set " + path, "\"" + parts[i] + "\" is inside a non-object");
    if (i + 1 == parts.size()) {
      for (const auto& group : synonyms)
        if (std::find(group.begin(), group.end(), parts[i]) != group.end())
          for (const auto& other : group)
            if (other != parts[i]) node->erase(other);
      (*node)[parts[i]] = v;
    } else {
      node = &(*node)[parts[i]];
    }
  }
}

static void collect_leaves(const json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) collect_leaves(it.value(), path + "/" + it.key(), out);
  } else if (j.is_array() && !j.empty() && j[0].is_object()) {
    for (std::size_t i = 0; i < j.size(); ++i) collect_leaves(j[i], path + "/" + std::to_string(i), out);
  } else {
    out.push_back(path);
  }
}

std::vector<std::string> json_leaves(const json& j) {
  std::vector<std::string> out;
  collect_leaves(j, "", out);
  return out;
}

namespace {

const Range kPos = Range::positive();
/// Most particles a scene may have (/particles/count), and so most particle diameters across its container.
constexpr double kMaxParticles = 1e7;
/// Steepest lean of a side wall from the vertical (degrees): beyond it a wall is nearly a floor or a roof.
constexpr double kMaxWallTiltDeg = 75;

std::string text_of(double v) {
  std::ostringstream t;
  t << v;
  return t.str();
}
const Range kNonNeg = Range::non_negative();

void parse_particles(JsonObject o, Scene& s) {
  ParticleSpec& p = s.particles;
  p.density = o.number("density", kPos, p.density);
  p.inertia = o.string("inertia", {"solid_sphere", "disc"}, "solid_sphere") == "disc" ? Inertia::Disc
                                                                                       : Inertia::SolidSphere;
  if (const json* dj = o.raw("diameter")) {
    std::string path = o.path_of("diameter");
    if (dj->is_number()) {
      double d = dj->get<double>();
      if (!(d > 0) || !std::isfinite(d)) throw SpecError(path, "must be > 0, got " + dj->dump());
      p.d_min = p.d_max = d;
    } else {
      JsonObject d(*dj, path);
      auto lo = d.number("min", kPos), hi = d.number("max", kPos);
      if (!lo) throw SpecError(path + "/min", "required (smallest diameter, m, > 0)");
      if (!hi) throw SpecError(path + "/max", "required (largest diameter, m, > 0)");
      p.d_min = *lo, p.d_max = *hi;
      d.finish();
      if (p.d_min > p.d_max)
        throw SpecError(path + "/min", "must be <= max (" + std::to_string(p.d_max) + "), got " + std::to_string(p.d_min));
    }
  }
  p.packing = o.string("packing", {"loose_square", "triangular"}, "loose_square") == "triangular"
                  ? ParticleSpec::Packing::Triangular
                  : ParticleSpec::Packing::LooseSquare;
  std::string which = o.one_of({"count", "bed_depth_over_d", "list", "from_state"});
  if (which.empty()) throw SpecError(o.path_of("count"), "give one of count, bed_depth_over_d, list or from_state");
  const json* f = o.raw("from_state");
  if (f) {
    // A bed saved by an earlier run (docs/restart.md): its particles, and the backend's section for
    // an exact continuation. Relative paths are from the working directory.
    const std::string path = o.path_of("from_state");
    if (!f->is_string() || f->get<std::string>().empty()) throw SpecError(path, "expected the path of a state file (a string)");
    try {
      s.restart = std::make_shared<const SavedState>(read_saved_state(f->get<std::string>()));
    } catch (const StateError& e) {
      throw SpecError(path, e.what());
    } catch (const nlohmann::json::exception& e) {
      throw SpecError(path, std::string("state file ") + f->get<std::string>() + " is damaged: " + e.what());
    }
    p.from_state = f->get<std::string>();
    p.list = s.restart->particles;
    p.nominal_d_mean = s.restart->d_mean;
    if (p.list.empty()) throw SpecError(path, "the state file holds no particles");
    p.count = static_cast<int>(p.list.size());
  }
  auto count = o.integer("count", Range::closed(1, kMaxParticles));
  auto depth = o.number("bed_depth_over_d", Range::open_closed(0, 1e5));
  const json* list = o.raw("list");
  if (count) p.count = static_cast<int>(*count);
  if (list) {
    std::string lpath = o.path_of("list");
    if (!list->is_array() || list->empty()) throw SpecError(lpath, "expected a non-empty array of particles");
    for (std::size_t i = 0; i < list->size(); ++i) {
      JsonObject q((*list)[i], lpath + "/" + std::to_string(i));
      ParticleInit pi;
      pi.x = q.number("x", Range{}).value_or(NAN);
      pi.y = q.number("y", Range{}).value_or(NAN);
      if (std::isnan(pi.x) || std::isnan(pi.y)) throw SpecError(q.path_of(std::isnan(pi.x) ? "x" : "y"), "required (m)");
      pi.d = q.number("d", kPos, p.d_min == p.d_max ? p.d_min : NAN);
      if (std::isnan(pi.d)) throw SpecError(q.path_of("d"), "required (m, > 0) when the diameter is a range");
      pi.vx = q.number("vx", Range{}, 0);
      pi.vy = q.number("vy", Range{}, 0);
      pi.omega = q.number("omega", Range{}, 0);
      q.finish();
      p.list.push_back(pi);
    }
    p.count = static_cast<int>(p.list.size());
  }
  if (depth) p.bed_depth_over_d = *depth;
  if (!p.list.empty()) {
    auto [lo, hi] = std::minmax_element(p.list.begin(), p.list.end(),
                                        [](const ParticleInit& a, const ParticleInit& b) { return a.d < b.d; });
    p.d_min = lo->d, p.d_max = hi->d;
  }
  o.finish();
}

/// container.wall_tilt_deg: one angle for both side walls, or {"left": a, "right": b}; degrees
/// from the vertical, positive outward.
void parse_wall_tilt(JsonObject& o, ContainerSpec& c) {
  const json* t = o.raw("wall_tilt_deg");
  if (!t) return;
  const std::string path = o.path_of("wall_tilt_deg");
  const Range r = Range::closed(-kMaxWallTiltDeg, kMaxWallTiltDeg);
  double left = 0, right = 0;
  if (t->is_number()) {
    left = right = t->get<double>();
    if (!r.contains(left)) throw SpecError(path, "must be " + r.text() + " (degrees from the vertical, positive outward), got " + t->dump());
  } else if (t->is_object()) {
    JsonObject to(*t, path);
    left = to.number("left", r, 0.0), right = to.number("right", r, 0.0);
    to.finish();
  } else {
    throw SpecError(path, "expected a number (degrees, both side walls) or {\"left\": deg, \"right\": deg}, got " + json_type_name(*t));
  }
  if (left != 0 && !c.left) throw SpecError(path, "tilts the left wall, which container.walls leaves out");
  if (right != 0 && !c.right) throw SpecError(path, "tilts the right wall, which container.walls leaves out");
  c.tilt_left = left * M_PI / 180, c.tilt_right = right * M_PI / 180;
}

void parse_container(JsonObject o, Scene& s, double d) {
  ContainerSpec& c = s.container;
  std::string w = o.one_of({"width", "width_over_d"});
  if (w.empty()) throw SpecError(o.path_of("width"), "give width (m) or width_over_d");
  if (auto v = o.number("width", kPos)) c.width = *v;
  if (auto v = o.number("width_over_d", kPos)) c.width = *v * d;
  // A container wider than kMaxParticles diameters holds more particle columns than a scene may
  // have particles (and its column count would not fit an int).
  if (c.width / d > kMaxParticles)
    throw SpecError(o.path_of(w), "the container is " + text_of(c.width / d) + " particle diameters wide; at most " +
                                      text_of(kMaxParticles) + " (the limit of /particles/count): width_over_d must be in (0, " +
                                      text_of(kMaxParticles) + "]");
  o.one_of({"wall_height", "wall_height_over_d"});
  c.wall_height = 100 * d;
  if (auto v = o.number("wall_height", kPos)) c.wall_height = *v;
  if (auto v = o.number("wall_height_over_d", kPos)) c.wall_height = *v * d;
  if (const json* walls = o.raw("walls")) {
    std::string path = o.path_of("walls");
    if (!walls->is_array()) throw SpecError(path, "expected an array of \"floor\", \"left\", \"right\"");
    c.floor = c.left = c.right = false;
    for (std::size_t i = 0; i < walls->size(); ++i) {
      const json& wj = (*walls)[i];
      std::string name = wj.is_string() ? wj.get<std::string>() : "";
      if (name == "floor") c.floor = true;
      else if (name == "left") c.left = true;
      else if (name == "right") c.right = true;
      else throw SpecError(path + "/" + std::to_string(i), "unknown wall " + wj.dump() + " (allowed: floor, left, right)");
    }
  }
  parse_wall_tilt(o, c);
  o.finish();
  // Walls leaning outward widen the container above a narrow floor (a V): it must be wider than
  // the largest particle somewhere below the walls' top.
  if (c.width <= s.particles.d_max && !(c.left && c.right && width_at(c, c.wall_height) > s.particles.d_max))
    throw SpecError(o.path_of(w), "container narrower than the largest particle (" + std::to_string(c.width) +
                                      " m <= d_max " + std::to_string(s.particles.d_max) + " m)");
  // Walls leaning inward meet above the floor; the container must stay wider than the largest
  // particle up to the walls' top.
  if (c.left && c.right && width_at(c, c.wall_height) <= s.particles.d_max && c.width > s.particles.d_max) {
    const double meet = c.width / -(std::tan(c.tilt_left) + std::tan(c.tilt_right));
    throw SpecError(o.path_of("wall_tilt_deg"), "the walls lean inward so far that the container is narrower than the "
                                                "largest particle below the walls' top (they meet " +
                                                    text_of(meet / d) + " d above the floor, the walls are " +
                                                    text_of(c.wall_height / d) + " d tall): lean them less or lower "
                                                    "container.wall_height");
  }
}

void parse_vibration(JsonObject o, Scene& s, double d) {
  VibrationSpec& v = s.vibration;
  v.frequency = o.number("frequency", Range::closed(0, 1e5), 0);
  std::string which = o.one_of({"amplitude", "amplitude_over_d", "gamma"});
  double a = 0;
  if (auto x = o.number("amplitude", kNonNeg)) a = *x;
  if (auto x = o.number("amplitude_over_d", kNonNeg)) a = *x * d;
  if (auto x = o.number("gamma", kNonNeg)) {
    if (v.frequency <= 0) throw SpecError(o.path_of("gamma"), "needs frequency > 0");
    double w = 2 * M_PI * v.frequency;
    a = *x * s.gravity / (w * w);
  }
  v.amplitude = a;
  v.ramp_cycles = o.number("ramp_cycles", Range::closed(0, 1000), 1);
  o.finish();
  if (a > 0 && v.frequency <= 0)
    throw SpecError(o.path_of(which), "an amplitude needs frequency > 0 (got frequency 0)");
}

/// particle_wall.side_friction_phase_deg: [[from, to], ...] in degrees of the container's phase.
std::vector<PhaseWindow> parse_friction_phase(JsonObject& o) {
  std::vector<PhaseWindow> out;
  const json* w = o.raw("side_friction_phase_deg");
  if (!w) return out;
  const std::string path = o.path_of("side_friction_phase_deg");
  const std::string shape = "expected [[from_deg, to_deg], ...], each in [0, 360], from != to (from > to wraps through 360)";
  if (!w->is_array() || w->empty()) throw SpecError(path, shape);
  for (std::size_t i = 0; i < w->size(); ++i) {
    const json& p = (*w)[i];
    const std::string pi = path + "/" + std::to_string(i);
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) throw SpecError(pi, shape);
    PhaseWindow pw{p[0].get<double>(), p[1].get<double>()};
    for (int k = 0; k < 2; ++k) {
      const double v = k ? pw.to_deg : pw.from_deg;
      if (!(v >= 0 && v <= 360)) throw SpecError(pi + "/" + std::to_string(k), "must be in [0, 360] degrees, got " + p[k].dump());
    }
    if (pw.from_deg == pw.to_deg) throw SpecError(pi, "an empty window (from == to); " + shape);
    out.push_back(pw);
  }
  return out;
}

MaterialPair parse_pair(JsonObject o, std::vector<PhaseWindow>* side_friction_phase = nullptr) {
  MaterialPair m;
  if (side_friction_phase) *side_friction_phase = parse_friction_phase(o);
  auto k_n = o.number("k_n", kPos);
  if (!k_n) throw SpecError(o.path_of("k_n"), "required (normal stiffness, N/m, > 0)");
  m.k_n = *k_n;
  std::string damp = o.one_of({"nu_n", "restitution"});
  if (damp.empty()) throw SpecError(o.path_of("nu_n"), "give nu_n (N s/m, >= 0) or restitution (in (0, 1])");
  m.nu_n = o.number("nu_n", kNonNeg, 0);
  m.restitution = o.number("restitution", Range::open_closed(0, 1));
  m.k_t = o.number("k_t", kNonNeg, m.k_n);
  m.mu = o.number("mu", Range::closed(0, 1e3), 0);
  o.finish();
  return m;
}

void parse_materials(JsonObject o, Scene& s) {
  auto pp = o.object("particle_particle");
  if (!pp) throw SpecError(o.path_of("particle_particle"), "required");
  s.materials.pp = parse_pair(*pp);
  if (auto pw = o.object("particle_wall")) s.materials.pw = parse_pair(*pw, &s.materials.side_friction_phase);
  else s.materials.pw = s.materials.pp;
  o.finish();
}

void parse_time_step(JsonObject o, Scene& s) {
  std::string which = o.one_of({"dt", "fraction_of_contact_time"});
  if (which.empty()) throw SpecError(o.path_of("dt"), "give dt (s) or fraction_of_contact_time");
  s.time_step.dt = o.number("dt", Range::open_closed(0, 1));
  s.time_step.fraction_of_contact = o.number("fraction_of_contact_time", Range::open_closed(0, 10));
  o.finish();
}

void parse_until(const json& u, const std::string& path, RunLength& r) {
  if (!u.is_object()) throw SpecError(path, "expected an object {\"observables.<name>.<value>\": {\"ci_half_width_rel\": x}, ..., \"max_cycles\": N}");
  for (auto it = u.begin(); it != u.end(); ++it) {
    const std::string kp = path + "/" + it.key();
    if (it.key() == "max_cycles") {
      if (!it.value().is_number_integer() || it.value().get<long long>() < 1 || it.value().get<long long>() > 100000000)
        throw SpecError(kp, "expected an integer in [1, 1e8] (the most measured cycles a round may have)");
      r.until.max_cycles = static_cast<int>(it.value().get<long long>());
      continue;
    }
    if (it.key() == "growth") {
      if (!it.value().is_number_integer() || it.value().get<long long>() < 2 || it.value().get<long long>() > 100)
        throw SpecError(kp, "expected an integer in [2, 100] (each round measures this many times the cycles of the one before)");
      r.until.growth = static_cast<int>(it.value().get<long long>());
      continue;
    }
    if (it.key().rfind("observables.", 0) != 0 || std::count(it.key().begin(), it.key().end(), '.') < 2)
      throw SpecError(kp, "expected a dotted path to an observable value, \"observables.<name>.<value>\" (or \"max_cycles\", \"growth\")");
    if (!it.value().is_object() || it.value().size() != 1)
      throw SpecError(kp, "expected {\"ci_half_width_rel\": x} or {\"ci_half_width_abs\": y}");
    StopCriterion c;
    c.path = it.key();
    // The one key: the value's iterator outlives both references (items() returns a temporary).
    const auto only = it.value().begin();
    const std::string k = only.key();
    const json& v = only.value();
    if (k != "ci_half_width_rel" && k != "ci_half_width_abs")
      throw SpecError(kp + "/" + k, "unknown key (allowed: ci_half_width_rel, ci_half_width_abs)");
    if (!v.is_number() || !(v.get<double>() > 0) || !std::isfinite(v.get<double>()) || (k == "ci_half_width_rel" && v.get<double>() > 10))
      throw SpecError(kp + "/" + k, k == "ci_half_width_rel" ? "expected a number in (0, 10] (a fraction of |value|)"
                                                             : "expected a finite number > 0 (in the value's unit)");
    (k == "ci_half_width_rel" ? c.rel : c.abs) = v.get<double>();
    r.until.criteria.push_back(c);
  }
  if (r.until.criteria.empty()) throw SpecError(path, "names no interval to wait for");
  if (r.until.max_cycles == 0) throw SpecError(path + "/max_cycles", "required (the most measured cycles a round may have)");
}

void parse_run(JsonObject o, Scene& s) {
  RunLength& r = s.run;
  if (const json* st = o.raw("settle")) {
    std::string path = o.path_of("settle");
    if (st->is_boolean()) {
      r.settle_enabled = st->get<bool>();
    } else {
      JsonObject so(*st, path);
      // Bounded like run.duration: a run converts each of these times to a step count.
      r.settle.min_time = so.number("min_time", Range::closed(0, 1e6), r.settle.min_time);
      r.settle.max_time = so.number("max_time", Range::closed(0, 1e6), r.settle.max_time);
      r.settle.ke_per_particle_over_mgd = so.number("ke_per_particle_over_mgd", kPos, r.settle.ke_per_particle_over_mgd);
      r.settle.check_interval = so.number("check_interval", Range::open_closed(0, 1e6), r.settle.check_interval);
      so.finish();
      if (r.settle.min_time > r.settle.max_time)
        throw SpecError(path + "/min_time", "must be <= max_time");
    }
  }
  r.warmup_cycles = static_cast<int>(o.integer("warmup_cycles", Range::closed(0, 1e7), r.warmup_cycles));
  r.measure_cycles = static_cast<int>(o.integer("measure_cycles", Range::closed(0, 1e8), r.measure_cycles));
  r.duration = o.number("duration", Range::closed(0, 1e6), 0);
  if (const json* u = o.raw("until")) {
    parse_until(*u, o.path_of("until"), r);
    if (r.until.max_cycles < r.measure_cycles)
      throw SpecError(o.path_of("until") + "/max_cycles", "must be >= run.measure_cycles (" + std::to_string(r.measure_cycles) + ")");
  }
  o.finish();
}

const std::vector<std::string> kObservables = {"displacement_field", "convection",      "wall_shear",
                                               "wall_contacts",      "bed_state",       "momentum_closure",
                                               "surface_profile",    "stability_audit", "frames"};

/// frames: {"per_cycle": N, "cycles": [first, last], "formats": ["vtp", "lammps"]}.
void parse_frames(JsonObject o, Scene& s) {
  FrameSpec& f = s.frames;
  f.per_cycle = static_cast<int>(o.integer("per_cycle", Range::closed(1, 100000), f.per_cycle));
  if (const json* c = o.raw("cycles")) {
    const std::string path = o.path_of("cycles");
    if (!c->is_array() || c->size() != 2 || !(*c)[0].is_number_integer() || !(*c)[1].is_number_integer() ||
        (*c)[0].get<long long>() < 0 || (*c)[1].get<long long>() < (*c)[0].get<long long>() ||
        (*c)[1].get<long long>() > 100000000)
      throw SpecError(path, "expected [first, last]: measured cycles, integers with 0 <= first <= last <= 1e8");
    f.first_cycle = (*c)[0].get<long>(), f.last_cycle = (*c)[1].get<long>();
  }
  if (const json* fm = o.raw("formats")) {
    const std::string path = o.path_of("formats");
    if (!fm->is_array() || fm->empty()) throw SpecError(path, "expected a non-empty list of \"vtp\", \"lammps\"");
    f.vtp = f.lammps = false;
    for (std::size_t i = 0; i < fm->size(); ++i) {
      const std::string v = (*fm)[i].is_string() ? (*fm)[i].get<std::string>() : "";
      if (v == "vtp") f.vtp = true;
      else if (v == "lammps") f.lammps = true;
      else throw SpecError(path + "/" + std::to_string(i), "unknown format " + (*fm)[i].dump() + " (allowed: vtp, lammps)");
    }
  }
  o.finish();
}

void parse_native(JsonObject o, Scene& s) {
  NativeSettings& n = s.native;
  n.clamp_normal = o.boolean("clamp_normal", n.clamp_normal);
  n.coulomb_cap_abs_normal = o.string("coulomb_cap", {"positive_normal", "abs_normal"}, "positive_normal") == "abs_normal";
  n.skin_over_d = o.number("skin_over_d", Range::closed(0, 10), n.skin_over_d);
  n.max_overlap_fraction = o.number("max_overlap_fraction", Range::open_closed(0, 1), n.max_overlap_fraction);
  n.ke_blowup_factor = o.number("ke_blowup_factor", kPos, n.ke_blowup_factor);
  n.guard_interval = static_cast<int>(o.integer("guard_interval", Range::closed(1, 1e6), n.guard_interval));
  n.sort_interval = static_cast<int>(o.integer("sort_interval", Range::closed(0, 1e6), n.sort_interval));
  const std::string split = o.string("thread_split", {"measured", "even", "scrambled"}, "measured");
  n.thread_split = split == "even" ? ThreadSplit::Even : split == "scrambled" ? ThreadSplit::Scrambled : ThreadSplit::Measured;
  o.finish();
}

void parse_box2d(JsonObject o, Scene& s) {
  Box2DSettings& b = s.box2d;
  b.steps_per_cycle = static_cast<int>(o.integer("steps_per_cycle", Range::closed(10, 1e6), b.steps_per_cycle));
  b.velocity_iterations = static_cast<int>(o.integer("velocity_iterations", Range::closed(1, 1000), b.velocity_iterations));
  b.position_iterations = static_cast<int>(o.integer("position_iterations", Range::closed(0, 1000), b.position_iterations));
  b.restitution_threshold = o.number("restitution_threshold", kNonNeg);
  b.length_unit = o.number("length_unit", Range::closed(1e-6, 1), b.length_unit);
  b.static_dt = o.number("static_dt", Range::open_closed(0, 1), b.static_dt);
  b.wall_thickness_over_d = o.number("wall_thickness_over_d", Range::closed(1, 1000), b.wall_thickness_over_d);
  b.max_overlap_fraction = o.number("max_overlap_fraction", Range::open_closed(0, 1), b.max_overlap_fraction);
  b.overlap_check_interval =
      static_cast<int>(o.integer("overlap_check_interval", Range::closed(1, 1e6), b.overlap_check_interval));
  o.finish();
}

}  // namespace

Scene parse_scene(const json& spec) {
  Scene s;
  s.source = spec;
  s.leaves = json_leaves(spec);
  JsonObject root(spec, "");
  s.description = root.string("description", {}, "");
  s.seed = static_cast<std::uint64_t>(root.integer("seed", Range::closed(0, 9.007e15), 1));
  s.backend = root.string("backend", backend_block_names(), s.backend);
  s.gravity = root.number("gravity", Range::closed(0, 1e4), s.gravity);
  s.contact_model = root.string("contact_model", {}, s.contact_model);
  find_contact_model(s.contact_model, "/contact_model");

  auto particles = root.object("particles");
  if (!particles) throw SpecError("/particles", "required");
  parse_particles(*particles, s);
  const double d = s.particles.d_mean();
  const double depth_over_d = s.particles.bed_depth_over_d;

  if (auto c = root.object("container")) parse_container(*c, s, d);
  else s.container.present = false;
  if (auto v = root.object("vibration")) parse_vibration(*v, s, d);
  auto m = root.object("materials");
  if (!m) throw SpecError("/materials", "required");
  parse_materials(*m, s);
  if (auto t = root.object("time_step")) parse_time_step(*t, s);
  else s.time_step.fraction_of_contact = 0.1;  // the paper's dt = t_c / 10
  if (auto r = root.object("run")) parse_run(*r, s);
  if (const json* obs = root.raw("observables")) {
    if (!obs->is_array()) throw SpecError("/observables", "expected an array of names");
    for (std::size_t i = 0; i < obs->size(); ++i) {
      const json& o = (*obs)[i];
      std::string path = "/observables/" + std::to_string(i);
      if (!o.is_string()) throw SpecError(path, "expected an observable name, got " + json_type_name(o));
      std::string name = o.get<std::string>();
      if (std::find(kObservables.begin(), kObservables.end(), name) == kObservables.end()) {
        std::string hint = did_you_mean(name, kObservables);
        std::string all;
        for (const auto& k : kObservables) all += (all.empty() ? "" : ", ") + k;
        throw SpecError(path, "unknown observable \"" + name + "\"" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                                  " (allowed: " + all + ")");
      }
      s.observables.push_back(name);
    }
  }
  if (auto f = root.object("frames")) {
    parse_frames(*f, s);
    if (!s.wants("frames")) throw SpecError("/frames", "sets up frames, but /observables does not request \"frames\"");
  }
  if (auto n = root.object("native")) parse_native(*n, s);
  if (auto b = root.object("box2d")) parse_box2d(*b, s);
  root.finish();
  for (const StopCriterion& c : s.run.until.criteria) {
    const std::string name = c.path.substr(12, c.path.find('.', 12) - 12);
    if (std::find(s.observables.begin(), s.observables.end(), name) == s.observables.end())
      throw SpecError("/run/until/" + c.path, "waits for the observable \"" + name + "\", which /observables does not request");
  }
  if (s.run.until.active() && (!s.vibration.active() || s.run.measure_cycles < 1))
    throw SpecError("/run/until", "needs a vibrated scene with run.measure_cycles >= 1 (its first round)");

  // Cross-field checks: geometry and run length.
  if (depth_over_d > 0) {
    if (!s.container.present) throw SpecError("/particles/bed_depth_over_d", "needs a container");
    // The paper's Table 1 ties N = 1000 to W/d = 50 and H/d = 20: N = (H/d)(W/d).
    const double count = std::round(depth_over_d * s.container.width / d);
    if (count < 1) throw SpecError("/particles/bed_depth_over_d", "gives no particles");
    if (count > kMaxParticles)
      throw SpecError("/particles/bed_depth_over_d", "gives " + text_of(count) + " particles with the container's width (at most " +
                                                         text_of(kMaxParticles) + ", the limit of /particles/count)");
    s.particles.count = static_cast<int>(count);
  }
  if (s.particles.packing == ParticleSpec::Packing::Triangular) {
    if (!s.particles.list.empty())
      throw SpecError("/particles/packing", "places a generated bed: give count or bed_depth_over_d, not a list or a state file");
    if (s.particles.d_min != s.particles.d_max)
      throw SpecError("/particles/packing", "\"triangular\" needs discs of one diameter (particles.diameter a number)");
    if (!s.container.present || s.container.tilted())
      throw SpecError("/particles/packing", "\"triangular\" needs a container with vertical side walls");
    if (s.container.width < 2 * s.particles.d_max)
      throw SpecError("/container/width", "too narrow for a triangular lattice (at least 2 diameters)");
  }
  if (s.container.present && s.particles.list.empty()) {
    // Generated packing: particles on a loose square lattice of pitch 1.05 d_max must fit below
    // the wall top (they fall and settle from there).
    const double cols = std::floor(s.container.width / (1.05 * s.particles.d_max));
    if (cols < 1) throw SpecError("/container/width", "too narrow for one particle column");
    if (!s.container.floor)
      throw SpecError("/container/walls", "a generated packing needs a floor (give an explicit particle list)");
    // A bed taller than its walls spills over them. Its least possible height: the discs' area over
    // the floor's width at the densest packing of discs in the plane (pi / sqrt(12) = 0.9069), so
    // this refuses only beds that cannot fit, whatever they settle to.
    if (s.container.left || s.container.right) {
      const double dm = s.particles.d_mean(), area = s.particles.count * M_PI / 4 * dm * dm;
      const double least = area / (0.9069 * std::max(s.container.width, width_at(s.container, s.container.wall_height)));
      if (least > s.container.wall_height)
        throw SpecError("/particles/count", text_of(static_cast<double>(s.particles.count)) + " particles make a bed at least " +
                                                text_of(least / dm) + " d deep, taller than the walls (" +
                                                text_of(s.container.wall_height / dm) +
                                                " d): use fewer particles or raise container.wall_height");
    }
  }
  if (!s.container.present && s.particles.list.empty())
    throw SpecError("/particles", "a scene without a container needs an explicit particle list");
  if (s.vibration.active() && s.run.measure_cycles + s.run.warmup_cycles == 0 && s.run.duration <= 0)
    throw SpecError("/run/measure_cycles", "a vibrated scene needs warmup_cycles + measure_cycles >= 1");
  if (!s.vibration.active() && s.run.duration <= 0 && s.container.present && !s.run.settle_enabled)
    throw SpecError("/run/duration", "a static scene without settling needs duration > 0 (s)");
  if (!s.vibration.active() && s.run.duration <= 0 && !s.container.present)
    throw SpecError("/run/duration", "required for a scene without vibration (s, > 0)");
  if (s.container.present) {
    // A saved soft-sphere bed presses into its walls a little: up to a tenth of a diameter is its
    // contact, beyond that the state belongs to another container.
    const bool saved = !s.particles.from_state.empty();
    const double slack = saved ? 0.1 : 0.0;
    for (std::size_t i = 0; i < s.particles.list.size(); ++i) {
      const auto& p = s.particles.list[i];
      std::string path = saved ? "/particles/from_state" : "/particles/list/" + std::to_string(i);
      const std::string which = saved ? "particle " + std::to_string(i) + " of the state file lies " : "particle ";
      const ContainerSpec& c = s.container;
      const double least = (0.5 - slack) * p.d;
      if ((c.left && side_wall_frame(c, true).distance(p.x, p.y) < least) ||
          (c.right && side_wall_frame(c, false).distance(p.x, p.y) < least))
        throw SpecError(saved ? path : path + "/x",
                        which + (c.tilted() ? "outside the container (its distance from each side wall must be >= d/2)"
                                            : "outside the container (x must be in [d/2, W - d/2])") +
                            (saved ? " (was it saved for another container?)" : ""));
      if (s.container.floor && p.y < least)
        throw SpecError(saved ? path : path + "/y", which + "below the floor (y must be >= d/2)");
    }
  }
  // A leaning wall changes how many lattice points a row holds: build the packing now, so that a
  // container too narrow for the bed is refused here (naming the tilt), not when a backend starts.
  if (s.container.present && s.container.tilted() && s.particles.list.empty()) initial_particles(s);
  check_time_step_limits(s);
  return s;
}

}  // namespace shaker
