#include "results/point_values.h"

#include <cmath>
#include <map>

#include "results/flow_direction.h"

namespace shaker::report {

using nlohmann::json;

double number_at(const json& j, const std::string& pointer) {
  try {
    json::json_pointer p(pointer);
    if (!j.contains(p)) return kNaN;
    const json& v = j[p];
    return v.is_number() ? v.get<double>() : kNaN;
  } catch (const std::exception&) {
    return kNaN;
  }
}

const json* block_of(const json& result, const std::string& block) {
  const json::json_pointer p("/observables/" + block);
  if (!result.contains(p)) return nullptr;
  const json& b = result[p];
  if (!b.is_object()) return nullptr;
  if (b.contains("applicable") && b["applicable"].is_boolean() && !b["applicable"].get<bool>()) return nullptr;
  return &b;
}

SeedSample sample_of(const json& result, const Quantity& q) {
  SeedSample s;
  const json* b = block_of(result, q.block);
  if (!b) return s;
  s.value = number_at(result, q.value_ptr);
  if (!std::isfinite(s.value)) {
    s.value = kNaN;
    return s;
  }
  s.cycles = b->contains("cycles") && (*b)["cycles"].is_number() ? (*b)["cycles"].get<double>() : 0;
  try {
    json::json_pointer p(q.ci_ptr);
    if (!q.ci_ptr.empty() && result.contains(p)) {
      const json& ci = result[p];
      if (ci.is_array() && ci.size() == 2 && ci[0].is_number() && ci[1].is_number()) {
        s.lo = ci[0].get<double>();
        s.hi = ci[1].get<double>();
        if (!std::isfinite(s.lo) || !std::isfinite(s.hi)) s.lo = s.hi = kNaN;
      }
    }
  } catch (const std::exception&) {
  }
  return s;
}

Combined combined(const ResultSet& rs, int config, int point, const Quantity& q) {
  std::vector<SeedSample> v;
  for (int i : rs.runs_at(config, point)) v.push_back(sample_of(rs.runs[static_cast<std::size_t>(i)].result, q));
  return combine_seeds(v);
}

const char* wall_name(Wall w) { return w == Wall::Left ? "left" : "right"; }

Quantity block_quantity(const std::string& block, const std::string& key) {
  return {key, key, "", "/observables/" + block + "/" + key, "/observables/" + block + "/ci95/" + key, block};
}

Combined combined_over_weight(const ResultSet& rs, int config, int point, const Quantity& q) {
  const auto& runs = rs.runs_at(config, point);
  if (runs.empty()) return Combined{};
  const json* b = block_of(rs.runs[static_cast<std::size_t>(runs[0])].result, "wall_shear");
  if (!b || !b->contains("bed_weight_N") || !(*b)["bed_weight_N"].is_number()) return Combined{};
  const double mg = (*b)["bed_weight_N"].get<double>();
  Combined v = combined(rs, config, point, q);
  v.value /= mg, v.lo /= mg, v.hi /= mg;
  return v;
}

Quantity wall_quantity(Wall w, const std::string& key) {
  const std::string side = wall_name(w);
  return {key + "_" + side, key + " (" + side + ")", "", "/observables/convection/" + side + "/" + key,
          "/observables/convection/" + side + "/ci95/" + key, "convection"};
}

namespace {

std::string seed_direction(const json& result, Wall w) {
  const json* b = block_of(result, "convection");
  if (!b) return "";
  const json::json_pointer p(std::string("/") + wall_name(w) + "/direction");
  return b->contains(p) && (*b)[p].is_string() ? (*b)[p].get<std::string>() : "";
}

/// Whether the seed located a cell at the wall (its J interval excludes 0): the cell geometry is
/// meaningful only there. v2 records keep that as J_direction; in v1 records it is the direction.
bool has_cell(const json& result, Wall w) {
  const json* b = block_of(result, "convection");
  if (!b) return false;
  json::json_pointer p(std::string("/") + wall_name(w) + "/J_direction");
  if (!b->contains(p)) p = json::json_pointer(std::string("/") + wall_name(w) + "/direction");
  if (!b->contains(p) || !(*b)[p].is_string()) return false;
  const std::string d = (*b)[p].get<std::string>();
  return d == "down" || d == "up";
}

}  // namespace

std::string combined_direction(const ResultSet& rs, int config, int point, Wall w) {
  const auto& runs = rs.runs_at(config, point);
  std::vector<std::string> dirs;
  for (int i : runs) {
    std::string d = seed_direction(rs.runs[static_cast<std::size_t>(i)].result, w);
    if (!d.empty()) dirs.push_back(d);
  }
  if (dirs.empty()) return "n/a";
  if (dirs.size() == 1) return dirs[0];
  // v2 records carry the wall band, whose combined interval decides; v1 records only J.
  Combined band = combined(rs, config, point, wall_quantity(w, "band_dy_rel_over_d_per_cycle"));
  if (band.has_interval()) {
    if (band.hi < 0) return "down";
    if (band.lo > 0) return "up";
    return "none";
  }
  Combined j = combined(rs, config, point, wall_quantity(w, "J_per_cycle"));
  if (j.above_zero()) return "down";
  if (j.below_zero()) return "up";
  return j.has_interval() ? "none" : "n/a";
}

std::string direction_tally(const ResultSet& rs, int config, int point, Wall w) {
  std::map<std::string, int> n;
  int total = 0;
  for (int i : rs.runs_at(config, point)) {
    std::string d = seed_direction(rs.runs[static_cast<std::size_t>(i)].result, w);
    if (d.empty()) continue;
    ++n[d];
    ++total;
  }
  std::string out;
  for (const auto& [d, k] : n) out += (out.empty() ? "" : ", ") + d + " " + std::to_string(k) + "/" + std::to_string(total);
  return out;
}

Combined cell_quantity(const ResultSet& rs, int config, int point, Wall w, const std::string& key) {
  std::vector<SeedSample> v;
  const Quantity q = wall_quantity(w, key);
  // Records with a wall band: a cell exists where the wall's pooled flow is resolved (the band's
  // direction is down or up and J agrees in sign, results/flow_direction.h), and then every seed's
  // centre counts. Records without one (definitions v1): the seeds whose J located a cell.
  const WallFlow flow = wall_flow(rs, config, point, w);
  if (flow.band.defined()) {
    if (flow.call != "down" && flow.call != "up") return Combined{};
    for (int i : rs.runs_at(config, point)) v.push_back(sample_of(rs.runs[static_cast<std::size_t>(i)].result, q));
    return combine_seeds(v);
  }
  for (int i : rs.runs_at(config, point)) {
    const json& r = rs.runs[static_cast<std::size_t>(i)].result;
    if (has_cell(r, w)) v.push_back(sample_of(r, q));
  }
  return combine_seeds(v);
}

Combined cell_quantity_wall_mean(const ResultSet& rs, int config, int point, const std::string& key) {
  return mean_of({cell_quantity(rs, config, point, Wall::Left, key), cell_quantity(rs, config, point, Wall::Right, key)});
}

Combined wall_mean(const ResultSet& rs, int config, int point, const std::string& key) {
  return mean_of({combined(rs, config, point, wall_quantity(Wall::Left, key)),
                  combined(rs, config, point, wall_quantity(Wall::Right, key))});
}

std::pair<int, double> block_coverage(const ResultSet& rs, int config, int point, const std::string& block) {
  int seeds = 0;
  double cycles = 0;
  for (int i : rs.runs_at(config, point)) {
    const json* b = block_of(rs.runs[static_cast<std::size_t>(i)].result, block);
    if (!b) continue;
    ++seeds;
    if (b->contains("cycles") && (*b)["cycles"].is_number()) cycles += (*b)["cycles"].get<double>();
  }
  return {seeds, cycles};
}

double measured_H_over_d(const ResultSet& rs, int config, int point) {
  double sum = 0;
  int n = 0;
  for (int i : rs.runs_at(config, point)) {
    const json& r = rs.runs[static_cast<std::size_t>(i)].result;
    double h = number_at(r, "/observables/convection/H_over_d");
    if (!std::isfinite(h)) h = number_at(r, "/settled_height_over_d");
    if (std::isfinite(h) && h > 0) {
      sum += h;
      ++n;
    }
  }
  return n ? sum / n : kNaN;
}

}  // namespace shaker::report
