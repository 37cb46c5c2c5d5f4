#include "report/contact_model_table.h"

#include "results/format.h"

namespace shaker::report {

namespace {

Quantity ws(const std::string& id, const std::string& label, const std::string& unit, const std::string& path) {
  return {id, label, unit, "/observables/wall_shear/" + path, "/observables/wall_shear/ci95/" + path, "wall_shear"};
}
Quantity wc(const std::string& id, const std::string& label, const std::string& unit) {
  return {id, label, unit, "/observables/wall_contacts/" + id, "/observables/wall_contacts/ci95/" + id, "wall_contacts"};
}
HeadlineQuantity direction(Wall w) {
  HeadlineQuantity h;
  h.q = {std::string("direction_") + wall_name(w), std::string("direction at the ") + wall_name(w) + " wall", "",
         "", "", "convection"};
  h.direction = true;
  h.wall = w;
  return h;
}
HeadlineQuantity flux(Wall w) {
  HeadlineQuantity h;
  h.q = wall_quantity(w, "J_per_cycle");
  h.q.id = std::string("J_") + wall_name(w);
  h.q.label = std::string("J ") + wall_name(w);
  h.q.unit = "particles/cycle";
  return h;
}

std::string direction_cell(const ResultSet& rs, int c, int p, Wall w) {
  std::string d = combined_direction(rs, c, p, w);
  if (rs.runs_at(c, p).size() > 1 && d != "n/a") d += " (" + direction_tally(rs, c, p, w) + ")";
  return d;
}

}  // namespace

const std::vector<HeadlineQuantity>& headline_quantities() {
  static const std::vector<HeadlineQuantity> q = {
      direction(Wall::Left),
      direction(Wall::Right),
      flux(Wall::Left),
      flux(Wall::Right),
      {wall_quantity(Wall::Left, "band_flux_down_per_cycle")},
      {wall_quantity(Wall::Right, "band_flux_down_per_cycle")},
      {ws("net_tangential_N", "net side-wall drag (cycle-mean F_t)", "N", "net_tangential_N")},
      {ws("impulse_down_Ns", "downward impulse per cycle", "N s", "impulse_down_Ns")},
      {ws("impulse_up_Ns", "upward impulse per cycle", "N s", "impulse_up_Ns")},
      {ws("down_up_ratio", "down/up impulse ratio", "", "down_up_ratio")},
      {ws("net_flight_N", "net drag: flight share", "N", "net_by_window/flight")},
      {ws("net_impact_N", "net drag: impact share", "N", "net_by_window/impact")},
      {ws("net_rest_N", "net drag: rest share", "N", "net_by_window/rest")},
      {ws("net_fixed_impact_N", "net drag: impact share (fixed phase windows)", "N", "net_by_fixed_window/impact")},
      {ws("net_fixed_rest_N", "net drag: rest share (fixed phase windows)", "N", "net_by_fixed_window/rest")},
      {wc("onsets_rising_per_cycle", "wall-contact onsets while rising (flight)", "1/cycle")},
      {wc("onsets_falling_per_cycle", "wall-contact onsets while falling (flight)", "1/cycle")},
      {wc("onsets_impact_per_cycle", "wall-contact onsets at impact", "1/cycle")},
      {wc("onsets_rising_per_s", "onset rate while rising (flight)", "1/s")},
      {wc("onsets_falling_per_s", "onset rate while falling (flight)", "1/s")},
  };
  return q;
}

ContactModelTables contact_model_tables(const ResultSet& rs) {
  ContactModelTables out;
  Csv csv({"point", "point_fields", "configuration", "reference", "quantity", "unit", "value", "lo", "hi", "seeds",
           "cycles", "diff", "diff_lo", "diff_hi", "significant"});
  const int ref = rs.reference;
  for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
    std::vector<int> cols;
    for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c)
      if (rs.has(c, p)) cols.push_back(c);
    if (cols.empty()) continue;
    const ScenePoint& pt = rs.points[static_cast<std::size_t>(p)];
    const bool have_ref = ref >= 0 && rs.has(ref, p);
    Table t;
    t.caption = pt.name + (pt.differing.empty() ? "" : " (" + pt.differing + ")") +
                (have_ref ? "" : ": no native/paper_linear run at this point, so no differences are shown");
    t.header.push_back("quantity");
    for (int c : cols)
      t.header.push_back(rs.configs[static_cast<std::size_t>(c)].label + (c == ref ? " (paper model, reference)" : ""));
    std::vector<std::string> seeds_row{"runs (seeds)"};
    for (int c : cols) {
      std::string s;
      for (int i : rs.runs_at(c, p)) s += (s.empty() ? "" : " ") + rs.runs[static_cast<std::size_t>(i)].seed;
      seeds_row.push_back(std::to_string(rs.runs_at(c, p).size()) + " (seeds " + s + ")");
    }
    t.rows.push_back(seeds_row);
    for (const auto& hq : headline_quantities()) {
      std::vector<std::string> row{hq.q.label + (hq.q.unit.empty() ? "" : " [" + hq.q.unit + "]")};
      for (int c : cols) {
        const std::string& label = rs.configs[static_cast<std::size_t>(c)].label;
        const std::string ref_label = have_ref ? rs.configs[static_cast<std::size_t>(ref)].label : "";
        const auto [bseeds, bcycles] = block_coverage(rs, c, p, hq.q.block);
        if (hq.direction) {
          std::string d = combined_direction(rs, c, p, hq.wall);
          std::string cell = direction_cell(rs, c, p, hq.wall) + "; " + fmt_coverage(bseeds, bcycles);
          std::string diff, sig;
          if (have_ref && c != ref) {
            std::string rd = combined_direction(rs, ref, p, hq.wall);
            if (d == "n/a" || rd == "n/a") diff = "n/a", sig = "n/a";
            else if (d == rd) diff = "same", sig = "no";
            else diff = "differs", sig = "yes";
            cell += "; " + (diff == "differs" ? "differs (ref: " + rd + ") ✱" : diff == "same" ? "same as ref" : "n/a");
          }
          row.push_back(cell);
          csv.row({pt.name, pt.differing, label, ref_label, hq.q.id, hq.q.unit, d, "", "", std::to_string(bseeds),
                   csv_num(bcycles), diff, "", "", sig});
          continue;
        }
        Combined v = combined(rs, c, p, hq.q);
        std::string cell = fmt_interval(v) + "; " + fmt_coverage(v.seeds, v.cycles);
        Combined d;
        std::string sig;
        if (have_ref && c != ref) {
          d = difference(v, combined(rs, ref, p, hq.q));
          sig = significance(d);
          cell += "; " + fmt_difference(d);
        }
        row.push_back(cell);
        csv.row({pt.name, pt.differing, label, ref_label, hq.q.id, hq.q.unit, csv_num(v.value), csv_num(v.lo),
                 csv_num(v.hi), std::to_string(v.seeds), csv_num(v.cycles), csv_num(d.value), csv_num(d.lo),
                 csv_num(d.hi), sig});
      }
      t.rows.push_back(row);
    }
    out.per_point.push_back(std::move(t));
  }
  out.csv = csv.str();
  return out;
}

}  // namespace shaker::report
