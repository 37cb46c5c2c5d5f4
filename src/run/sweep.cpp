#include "run/sweep.h"

#include <cmath>
#include <sstream>

#include "run/point_id.h"
#include "scene/reference_configuration.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"

namespace shaker {

using nlohmann::json;

bool is_sweep(const json& spec) {
  return spec.is_object() && (spec.contains("sweep") || spec.contains("backends") || spec.contains("contact_models") ||
                              spec.contains("seeds"));
}

namespace {

/// Most values of one axis, and most points of a sweep (the product of its axes).
constexpr std::size_t kMaxAxisValues = 10000;
constexpr std::size_t kMaxSweepPoints = 100000;

struct Axis {
  std::string key;   ///< dotted spec path ("" for backend/contact model/seed axes)
  std::string short_name;
  std::string pointer;  ///< where the spec gives the axis ("/sweep/gamma", "/seeds")
  std::vector<json> values;
};

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::vector<json> axis_values(const json& v, const std::string& path) {
  if (v.is_array()) {
    if (v.empty()) throw SpecError(path, "an axis needs at least one value");
    if (v.size() > kMaxAxisValues)
      throw SpecError(path, "lists " + std::to_string(v.size()) + " values; at most " + std::to_string(kMaxAxisValues) +
                                " values an axis");
    return std::vector<json>(v.begin(), v.end());
  }
  if (v.is_object()) {
    for (const char* k : {"from", "to", "step"})
      if (!v.contains(k) || !v[k].is_number()) throw SpecError(path + "/" + k, "required (number) in a range axis");
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "from" && it.key() != "to" && it.key() != "step")
        throw SpecError(path + "/" + it.key(), "unknown key (allowed: from, to, step)");
    double a = v["from"], b = v["to"], s = v["step"];
    if (!(s > 0) || b < a) throw SpecError(path + "/step", "must be > 0 with to >= from");
    std::vector<json> out;
    // The count in floating point first: (to - from) / step may be far beyond a long, or infinite.
    const double count = std::floor((b - a) / s + 1e-9) + 1;
    if (!(count <= static_cast<double>(kMaxAxisValues)))
      throw SpecError(path, "gives " + number_text(count) + " values (from " + number_text(a) + " to " + number_text(b) +
                                " in steps of " + number_text(s) + "); at most " + std::to_string(kMaxAxisValues) +
                                " values an axis");
    const long n = static_cast<long>(count) - 1;
    for (long i = 0; i <= n; ++i) out.push_back(a + static_cast<double>(i) * s);
    return out;
  }
  throw SpecError(path, "expected a list of values or {from, to, step}");
}

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) {
    std::ostringstream s;
    s << v.get<double>();
    return s.str();
  }
  return v.dump();
}

}  // namespace

std::vector<SweepPoint> expand_sweep(const json& spec, const std::string& backend_filter) {
  json base = spec;
  std::vector<Axis> axes;
  if (spec.contains("sweep")) {
    const json& sw = spec["sweep"];
    if (!sw.is_object()) throw SpecError("/sweep", "expected an object of axis -> values");
    for (auto it = sw.begin(); it != sw.end(); ++it) {
      Axis a;
      a.key = it.key();
      if (a.key.rfind("cases", 0) == 0) {
        // Zipped axis: each case is an object of dotted path -> value, applied together.
        a.short_name = "case";
        a.pointer = "/sweep/" + it.key();
        a.values = axis_values(it.value(), "/sweep/cases");
        for (std::size_t k = 0; k < a.values.size(); ++k)
          if (!a.values[k].is_object() || a.values[k].empty())
            throw SpecError("/sweep/cases/" + std::to_string(k), "expected an object of field -> value");
        axes.push_back(a);
        continue;
      }
      a.short_name = a.key.substr(a.key.rfind('.') + 1);
      a.pointer = "/sweep/" + it.key();
      a.values = axis_values(it.value(), a.pointer);
      axes.push_back(a);
    }
    base.erase("sweep");
  }
  auto list_axis = [&](const char* key, const char* field) {
    if (!spec.contains(key)) return;
    Axis a;
    a.key = field;
    a.short_name = field;
    a.pointer = std::string("/") + key;
    a.values = axis_values(spec[key], a.pointer);
    axes.push_back(a);
    base.erase(key);
  };
  list_axis("contact_models", "contact_model");
  list_axis("backends", "backend");
  list_axis("seeds", "seed");

  std::vector<SweepPoint> points;
  std::size_t total = 1;
  for (const auto& a : axes) {
    total *= a.values.size();  // each factor <= kMaxAxisValues: stops before the product could wrap
    if (total > kMaxSweepPoints)
      throw SpecError(a.pointer, "the sweep's axes up to this one give " + std::to_string(total) + " points; at most " +
                          std::to_string(kMaxSweepPoints) + " points a sweep");
  }
  for (std::size_t idx = 0; idx < total; ++idx) {
    SweepPoint p;
    p.spec = base;
    p.values = json::object();
    std::size_t rem = idx;
    std::vector<std::size_t> pick(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {  // last axis varies fastest
      pick[k] = rem % axes[k].values.size();
      rem /= axes[k].values.size();
    }
    std::ostringstream id;
    char num[16];
    std::snprintf(num, sizeof num, "%03zu", idx);
    id << num;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const json& v = axes[k].values[pick[k]];
      if (axes[k].key.rfind("cases", 0) == 0) {
        std::string label;
        for (auto c = v.begin(); c != v.end(); ++c) {
          p.values[c.key()] = c.value();
          apply_override(p.spec, c.key() + "=" + c.value().dump());
          label += (label.empty() ? "" : ",") + c.key().substr(c.key().rfind('.') + 1) + "=" + value_text(c.value());
        }
        id << "_" << label;
        continue;
      }
      p.values[axes[k].key] = v;
      apply_override(p.spec, axes[k].key + "=" + v.dump());
      id << "_" << (axes[k].key == "seed" ? "s" : axes[k].key == "backend" || axes[k].key == "contact_model"
                                                        ? ""
                                                        : axes[k].short_name + "=")
         << value_text(v);
    }
    p.index = static_cast<int>(idx);
    p.id = safe_point_id(id.str());
    points.push_back(std::move(p));
  }
  if (!backend_filter.empty()) {
    // A sweep whose points use several backends (a "backends" list, or "backend" inside cases or an
    // axis) is filtered to that backend's points; a single-backend sweep is switched to it.
    auto backend_of = [](const SweepPoint& q) { return q.spec.value("backend", std::string(kReferenceBackend)); };
    bool several = false;
    for (const auto& q : points) several = several || backend_of(q) != backend_of(points.front());
    if (several) {
      std::erase_if(points, [&](const SweepPoint& q) { return backend_of(q) != backend_filter; });
    } else {
      for (auto& q : points) q.spec["backend"] = backend_filter;
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) points[i].index = static_cast<int>(i);
  return points;
}

}  // namespace shaker
