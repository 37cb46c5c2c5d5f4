#include "report/answer_table.h"

#include <cmath>

#include "results/format.h"
#include "results/point_values.h"

namespace shaker::report {

namespace {

/// "yes" when every seed's edge-shift check of the window held, "no" when one failed, "n/a" (v1 records).
std::string edge_robust(const ResultSet& rs, int c, int p, const std::string& window) {
  std::string out = "n/a";
  for (int i : rs.runs_at(c, p)) {
    const nlohmann::json* b = block_of(rs.runs[static_cast<std::size_t>(i)].result, "wall_shear");
    if (!b) continue;
    const nlohmann::json::json_pointer ptr("/edge_shift/within_ci95/" + window);
    if (!b->contains(ptr) || !(*b)[ptr].is_boolean()) continue;
    if (!(*b)[ptr].get<bool>()) return "no";
    out = "yes";
  }
  return out;
}

/// "P15: W/d 50, f 20 Hz, Γ 1.61, μ_pw 1, μ_pp 1": the point and the facts that tell the rows apart.
std::string scene_label(const ScenePoint& pt) {
  const SceneFacts& f = pt.facts;
  std::string lean;
  if (f.tilt_left_deg != 0 || f.tilt_right_deg != 0)
    lean = f.tilt_left_deg == f.tilt_right_deg ? ", walls lean " + fmt(f.tilt_left_deg) + "°"
                                               : ", walls lean " + fmt(f.tilt_left_deg) + "°/" + fmt(f.tilt_right_deg) + "°";
  return pt.name + ": W/d " + fmt(f.W_over_d) + ", f " + fmt(f.frequency_hz) + " Hz, Γ " + fmt(f.gamma) + ", μ_pw " +
         fmt(f.mu_pw) + ", μ_pp " + fmt(f.mu_pp) + lean;
}

}  // namespace

bool answer_point(const SceneFacts& f) {
  return f.default_contact_choices && f.tilt_left_deg == 0 && f.tilt_right_deg == 0;
}

AnswerTable answer_table(const ResultSet& rs) {
  AnswerTable out;
  out.table.header = {"configuration", "scene", "left wall: direction, band flux [1/cycle]",
                      "right wall: direction, band flux [1/cycle]", "net drag [M g]", "down/up impulse ratio",
                      "drag at impact [M g]", "drag at rest [M g]", "split holds ±5°"};
  Csv csv({"configuration", "point", "direction_left", "band_flux_left", "band_flux_left_lo", "band_flux_left_hi",
           "direction_right", "band_flux_right", "band_flux_right_lo", "band_flux_right_hi", "net_over_Mg",
           "net_over_Mg_lo", "net_over_Mg_hi", "down_up_ratio", "down_up_ratio_lo", "down_up_ratio_hi",
           "impact_over_Mg", "rest_over_Mg", "split_holds"});
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c) {
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      if (!rs.has(c, p) || !answer_point(rs.points[static_cast<std::size_t>(p)].facts)) continue;
      const std::string& label = rs.configs[static_cast<std::size_t>(c)].label;
      const std::string& point = rs.points[static_cast<std::size_t>(p)].name;
      std::vector<std::string> row{label, scene_label(rs.points[static_cast<std::size_t>(p)])};
      std::vector<std::string> crow{label, point};
      for (Wall w : {Wall::Left, Wall::Right}) {
        const std::string d = combined_direction(rs, c, p, w);
        const Combined f = combined(rs, c, p, wall_quantity(w, "band_flux_down_per_cycle"));
        row.push_back(d + (f.defined() ? ", " + fmt_interval(f) : ""));
        crow.insert(crow.end(), {d, csv_num(f.value), csv_num(f.lo), csv_num(f.hi)});
      }
      const Combined net = combined_over_weight(rs, c, p, block_quantity("wall_shear", "net_tangential_N"));
      const Combined ratio = combined(rs, c, p, block_quantity("wall_shear", "down_up_ratio"));
      const Combined impact = combined_over_weight(rs, c, p, block_quantity("wall_shear", "net_by_window/impact"));
      const Combined rest = combined_over_weight(rs, c, p, block_quantity("wall_shear", "net_by_window/rest"));
      const std::string at_impact = edge_robust(rs, c, p, "impact"), at_rest = edge_robust(rs, c, p, "rest");
      const std::string robust = at_impact == "n/a" ? "n/a" : at_impact == "yes" && at_rest == "yes" ? "yes" : "no";
      row.insert(row.end(), {fmt_interval(net), fmt_interval(ratio), fmt_interval(impact), fmt_interval(rest), robust});
      crow.insert(crow.end(), {csv_num(net.value), csv_num(net.lo), csv_num(net.hi), csv_num(ratio.value),
                               csv_num(ratio.lo), csv_num(ratio.hi), csv_num(impact.value), csv_num(rest.value), robust});
      csv.row(crow);
      // The table shows the runs that answer the question (the contact models on their two
      // containers, the friction and the f/Γ sweeps: H/d = 20 at W/d = 50 or 100) with a wall band.
      const SceneFacts& f = rs.points[static_cast<std::size_t>(p)].facts;
      const bool answer_scene = std::abs(f.H_nominal_over_d - 20) < 0.5 &&
                                (std::abs(f.W_over_d - 50) < 0.5 || std::abs(f.W_over_d - 100) < 0.5);
      const bool has_band = combined(rs, c, p, wall_quantity(Wall::Left, "band_flux_down_per_cycle")).defined();
      if (answer_scene && has_band) out.table.rows.push_back(row);
    }
  }
  out.csv = csv.str();
  out.note =
      "The answer first. Per configuration and scene point: the wall-band flow at each wall (docs/observables.md §4: the "
      "particles in the 3 d next to the wall against the bed at the same heights; \"down\" when its 95 % interval lies "
      "below 0; band flux = particles per cycle crossing the band downward) beside the side-wall drag of Fig. 4: net drag "
      "and the drag taken at impact and at rest (event windows, §2) in bed weights, and the down/up impulse ratio. "
      "\"split holds ±5°\": whether moving each window edge by 5° changes the impact and rest shares by less than their "
      "interval half-widths in every seed; where it does not, the split is not a conclusion. Shown: the contact models "
      "on their two containers and the friction and f/Γ sweeps (H/d = 20, W/d = 50 or 100); every point with vertical "
      "walls and the default contact choices is in `answer.csv` (leaning walls, the phase-gated friction and the "
      "sensitivity variants are in their own sections and CSVs).";
  if (out.table.rows.empty()) out.note = "No finished runs.";
  return out;
}

}  // namespace shaker::report
