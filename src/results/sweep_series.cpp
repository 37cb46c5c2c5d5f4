#include "results/sweep_series.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "util/natural_order.h"

namespace shaker::report {

const std::vector<std::string>& width_fields() {
  static const std::vector<std::string> f = {"/container/width", "/container/width_over_d", "/particles/count"};
  return f;
}
const std::vector<std::string>& depth_fields() {
  static const std::vector<std::string> f = {"/particles/count", "/particles/bed_depth_over_d"};
  return f;
}
const std::vector<std::string>& amplitude_fields() {
  static const std::vector<std::string> f = {"/vibration/amplitude", "/vibration/amplitude_over_d", "/vibration/gamma"};
  return f;
}
std::vector<std::string> amplitude_frequency_fields() {
  auto f = amplitude_fields();
  f.push_back("/vibration/frequency");
  return f;
}
const std::vector<std::string>& wall_friction_fields() {
  static const std::vector<std::string> f = {"/materials/particle_wall/mu"};
  return f;
}
const std::vector<std::string>& friction_fields() {
  static const std::vector<std::string> f = {"/materials/particle_wall/mu", "/materials/particle_particle/mu"};
  return f;
}
const std::vector<std::string>& wall_tilt_fields() {
  static const std::vector<std::string> f = {"/container/wall_tilt_deg"};
  return f;
}
const std::vector<std::string>& restitution_fields() {
  static const std::vector<std::string> f = {"/materials/particle_particle/restitution", "/materials/particle_particle/nu_n",
                                             "/materials/particle_wall/restitution", "/materials/particle_wall/nu_n"};
  return f;
}

std::vector<std::string> geometry_fields() {
  auto f = width_fields();
  f.push_back("/particles/bed_depth_over_d");
  return f;
}

std::string alpha_regime(const SceneFacts& f) {
  const double a = f.alpha();
  if (!std::isfinite(a)) return "";
  return a <= 0.2 + 1e-9 ? "α ≤ 0.2" : "α > 0.2";
}

std::vector<Series> sweep_series(const ResultSet& rs, const std::vector<std::string>& removed, const PointNumber& x,
                                 const PointReading& y, int min_distinct_x, const PointGroup& split) {
  std::vector<Series> out;
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c) {
    std::map<std::string, std::vector<int>> families;
    std::map<std::string, nlohmann::json> family_spec;
    std::map<std::string, std::string> group_of;
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      if (!rs.has(c, p)) continue;
      nlohmann::json f = without_paths(rs.points[static_cast<std::size_t>(p)].spec, removed);
      const std::string group = split ? split(c, p) : "";
      std::string key = f.dump() + '\x1f' + group;
      group_of[key] = group;
      families[key].push_back(p);
      family_spec[key] = f;
    }
    std::vector<std::pair<std::string, Series>> found;
    for (const auto& [key, pts] : families) {
      Series s;
      s.config = c;
      std::set<double> xs;
      for (int p : pts) {
        SeriesPoint sp;
        sp.point = p;
        sp.x = x(c, p);
        if (!std::isfinite(sp.x)) continue;
        sp.y = y(c, p);
        xs.insert(sp.x);
        s.points.push_back(sp);
      }
      if (static_cast<int>(xs.size()) < min_distinct_x) continue;
      std::sort(s.points.begin(), s.points.end(), [](const SeriesPoint& a, const SeriesPoint& b) {
        return a.x != b.x ? a.x < b.x : a.point < b.point;
      });
      found.emplace_back(key, s);
    }
    std::vector<nlohmann::json> specs;
    for (const auto& f : found) {
      nlohmann::json spec = family_spec[f.first];
      // A stopping rule tells a family apart as a whole: "run.until=on", not its every criterion.
      const nlohmann::json::json_pointer until("/run/until");
      spec[until] = spec.contains(until) ? "on" : "off";  // "off", not "(unset)", beside a family that has one
      specs.push_back(spec);
    }
    auto names = differing_leaves(specs);
    std::vector<Series> mine;
    for (std::size_t i = 0; i < found.size(); ++i) {
      Series s = found[i].second;
      s.family = found.size() > 1 ? names[i] : "";
      const std::string& g = group_of[found[i].first];
      if (!g.empty()) s.family = g + (s.family.empty() ? "" : ", " + s.family);
      s.label = rs.configs[static_cast<std::size_t>(c)].label + (s.family.empty() ? "" : " [" + s.family + "]");
      mine.push_back(std::move(s));
    }
    // Legends in a natural order (5, 10, 20, 30 Hz), not the order of the families' JSON text.
    std::stable_sort(mine.begin(), mine.end(), [](const Series& a, const Series& b) { return natural_less(a.family, b.family); });
    for (auto& s : mine) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace shaker::report
