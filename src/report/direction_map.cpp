#include "report/direction_map.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "results/flow_direction.h"
#include "results/format.h"
#include "results/point_values.h"
#include "results/sweep_series.h"

namespace shaker::report {

namespace {

std::vector<std::string> map_fields(bool with_frequency) {
  std::vector<std::string> f = wall_tilt_fields();
  for (const auto& a : amplitude_fields()) f.push_back(a);
  if (with_frequency) f.push_back("/vibration/frequency");
  return f;
}

std::string family_key(const ResultSet& rs, int point, bool with_frequency) {
  return without_paths(rs.points[static_cast<std::size_t>(point)].spec, map_fields(with_frequency)).dump();
}

/// Everything the section reads of one point, pooled over its seeds.
struct MapReading {
  WallFlow left, right;
  std::string call;
  Combined drag, vertical, heap, flight, wall_mean_band;
  int period = 0;           ///< the largest period any seed shows (0: no bed_state)
  int waves = -1;           ///< seeds with standing waves (-1: no surface_profile)
  int seeds = 0;
  double cycles = 0;
};

MapReading read_point(const ResultSet& rs, int c, int p) {
  MapReading r;
  r.left = wall_flow(rs, c, p, Wall::Left);
  r.right = wall_flow(rs, c, p, Wall::Right);
  r.call = point_direction(r.left, r.right);
  r.wall_mean_band = mean_of({r.left.band, r.right.band});
  r.drag = combined_over_weight(rs, c, p, block_quantity("wall_shear", "net_tangential_N"));
  r.vertical = combined_over_weight(rs, c, p, block_quantity("wall_shear", "net_vertical_N"));
  r.heap = combined(rs, c, p, block_quantity("surface_profile", "heap_over_d"));
  r.flight = combined(rs, c, p, block_quantity("bed_state", "flight_deg"));
  r.seeds = r.left.band.seeds;
  r.cycles = r.left.band.cycles;
  for (int i : rs.runs_at(c, p)) {
    const auto& res = rs.runs[static_cast<std::size_t>(i)].result;
    if (const auto* b = block_of(res, "bed_state"); b && b->contains("period_cycles") && (*b)["period_cycles"].is_number_integer())
      r.period = std::max(r.period, (*b)["period_cycles"].get<int>());
    if (const auto* s = block_of(res, "surface_profile"); s && s->contains("standing_waves") && (*s)["standing_waves"].is_boolean())
      r.waves = std::max(r.waves, 0) + ((*s)["standing_waves"].get<bool>() ? 1 : 0);
  }
  return r;
}

/// "down (down 2/2) · -0.09 [-0.1, -0.08] · J 0.4": the call, the seeds' own wall-band directions,
/// the pooled band displacement and J.
std::string wall_text(const WallFlow& w, const std::string& tally) {
  return w.call + (tally.empty() ? "" : " (" + tally + ")") + " · " + fmt_interval(w.band) + " · J " + fmt(w.j.value);
}

const char* kCalls[] = {"down", "up", "none", "unresolved", "mixed"};

Panel map_panel(const ResultSet& rs, const DirectionMap& m, const std::vector<MapReading>& readings, const Gnuplot& gp,
                const std::string& id) {
  Panel panel;
  panel.title = rs.configs[static_cast<std::size_t>(m.config)].label + ": wall-flow direction over lean and Γ";
  std::map<std::string, std::ostringstream> by_call;
  std::ostringstream period2, waves;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const MapReading& r = readings[i];
    if (r.call == "n/a") continue;
    const double size = 0.8 + 2.2 * std::min(1.0, std::abs(r.wall_mean_band.value) / 0.15);
    by_call[r.call] << m.points[i].tilt_deg << ' ' << m.points[i].gamma << ' ' << (std::isfinite(size) ? size : 0.8) << '\n';
    if (r.period >= 2) period2 << m.points[i].tilt_deg << ' ' << m.points[i].gamma << '\n';
    if (r.waves > 0) waves << m.points[i].tilt_deg << ' ' << m.points[i].gamma << '\n';
  }
  const std::map<std::string, std::pair<int, std::string>> style = {{"down", {11, "#0072B2"}},
                                                                     {"up", {9, "#D55E00"}},
                                                                     {"none", {7, "#999999"}},
                                                                     {"unresolved", {6, "#000000"}},
                                                                     {"mixed", {12, "#CC79A7"}}};
  const std::map<std::string, std::string> label = {{"down", "down at the walls"},
                                                    {"up", "up at the walls (reversed)"},
                                                    {"none", "stopped (|band| < 0.01 d/cycle)"},
                                                    {"unresolved", "unresolved"},
                                                    {"mixed", "walls differ"}};
  std::vector<std::pair<std::string, std::string>> data;
  std::ostringstream plot;
  int k = 0;
  for (const char* call : kCalls) {
    auto it = by_call.find(call);
    if (it == by_call.end()) continue;
    const std::string file = std::string(call) + ".dat";
    data.emplace_back(file, it->second.str());
    const auto& [pt, colour] = style.at(call);
    plot << (k++ ? ", " : "plot ") << "'" << file << "' using 1:2:3 with points pt " << pt << " ps variable lc rgb '"
         << colour << "' title " << gp_quote(label.at(call));
  }
  if (!k) {
    panel.skipped = "no point with a wall-band reading";
    return panel;
  }
  if (!period2.str().empty()) {
    data.emplace_back("period2.dat", period2.str());
    plot << ", 'period2.dat' using 1:2 with points pt 1 ps 2.6 lc rgb '#009E73' title 'bed of period 2'";
  }
  if (!waves.str().empty()) {
    data.emplace_back("waves.dat", waves.str());
    plot << ", 'waves.dat' using 1:2 with points pt 2 ps 2.6 lc rgb '#E69F00' title 'standing waves'";
  }
  std::ostringstream s;
  s << "set title " << gp_quote(panel.title) << "\nset xlabel " << gp_quote("lean of both side walls θ [deg] (positive: outward)")
    << "\nset ylabel " << gp_quote("Γ = a (2πf)² / g") << "\nset key outside right top box opaque\n"
    << "set offsets graph 0.06, graph 0.06, graph 0.06, graph 0.06\nset grid\n" << plot.str() << "\n";
  std::string err;
  auto svg = gp.render(s.str(), data, 760, 420, &err);
  if (svg) panel.svg = inline_svg(*svg, id + "_");
  else panel.skipped = err;
  return panel;
}

bool flows(const std::string& call) { return call == "down" || call == "up"; }

}  // namespace

std::vector<DirectionMap> direction_maps(const ResultSet& rs) {
  std::map<std::pair<int, std::string>, DirectionMap> groups;
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c)
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      if (!rs.has(c, p)) continue;
      const SceneFacts& f = rs.points[static_cast<std::size_t>(p)].facts;
      const double tilt = std::isfinite(f.tilt_deg()) ? f.tilt_deg() : kNaN;
      if (!std::isfinite(tilt) || !std::isfinite(f.gamma)) continue;
      DirectionMap& m = groups[{c, family_key(rs, p, false)}];
      m.config = c;
      m.points.push_back({p, tilt, f.gamma});
    }
  std::vector<DirectionMap> out;
  for (auto& [key, m] : groups) {
    // A grid, not a cross of a lean sweep and a Γ sweep: at least two values of Γ with two leans each.
    std::map<double, std::set<double>> leans_at;
    for (const auto& q : m.points) leans_at[q.gamma].insert(q.tilt_deg);
    int rows = 0;
    for (const auto& [g, leans] : leans_at) rows += leans.size() >= 2;
    if (rows < 2) continue;
    std::sort(m.points.begin(), m.points.end(), [](const MapPoint& a, const MapPoint& b) {
      return a.tilt_deg != b.tilt_deg ? a.tilt_deg < b.tilt_deg : a.gamma < b.gamma;
    });
    out.push_back(std::move(m));
  }
  return out;
}

Figure direction_map_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  Figure fig;
  fig.id = "direction_map";
  fig.title = "Direction map: where the wall rolls go down, stop or reverse over the walls' lean and Γ";
  const std::vector<DirectionMap> maps = direction_maps(rs);
  if (maps.empty()) {
    fig.empty_reason = "no runs for this figure (no configuration has points over at least two values of Γ with two leans each)";
    return fig;
  }
  fig.caption = "Each point is one scene (W/d, H/d, f fixed) at a lean θ and a shaking strength Γ, its seeds pooled. Its "
                "direction (docs/direction_map.md): down or up where both walls' pooled band displacement excludes 0 and J "
                "agrees in sign, stopped where the band's 95 % interval lies within ±0.01 d/cycle, unresolved otherwise; "
                "marker size grows with |band|. Green +: a bed of period 2 (it lands every other cycle); orange ×: "
                "standing waves on the free surface. Drag and vertical force: of both side walls on the bed, in bed weights.";
  Csv csv({"configuration", "point", "tilt_deg", "gamma", "frequency_hz", "a_omega_m_s", "direction", "direction_left",
           "band_left_d_per_cycle", "band_left_lo", "band_left_hi", "J_left_per_cycle", "direction_right", "band_right_d_per_cycle",
           "band_right_lo", "band_right_hi", "J_right_per_cycle", "drag_over_Mg", "drag_lo", "drag_hi", "vertical_over_Mg",
           "vertical_lo", "vertical_hi", "heap_over_d", "heap_lo", "heap_hi", "flight_deg", "period_cycles",
           "seeds_with_standing_waves", "seeds", "cycles", "pooling"});
  Table points;
  points.caption = "Every point of the maps: the direction, each wall's call (the seeds' own wall-band directions) · pooled "
                   "band displacement [d/cycle] · J "
                   "[particles/cycle], the side walls' along-wall drag and vertical force on the bed (M g), the heap (d), "
                   "the flight per cycle, the bed's period and the seeds with standing waves. Two seeds that differ by "
                   "more than their errors are pooled with t = 12.7 (docs/report.md, \"Seeds\"): a wall can then be "
                   "unresolved although both seeds read one direction; a third seed decides it.";
  points.header = {"configuration", "θ", "Γ", "direction", "left wall", "right wall", "drag / M g", "vertical / M g", "heap [d]",
                   "flight [°]", "period", "waves", "seeds · cycles"};
  Table bounds;
  bounds.caption = "Where the call changes, per configuration: the onset of the wall flow along Γ at vertical walls (between "
                   "the highest Γ without a resolved flow below the first with one), and at each Γ the first outward lean whose "
                   "call differs from the vertical walls' (between it and the lean before); reversals (up at the walls) anywhere.";
  bounds.header = {"configuration", "onset at θ = 0", "outward lean that changes the call, by Γ", "reversed (up) at", "points"};
  std::map<std::tuple<int, double, double>, const MapReading*> by_config_tilt_gamma;  // (config, θ, Γ)
  std::vector<std::vector<MapReading>> all(maps.size());
  int panel_id = 0;
  for (std::size_t mi = 0; mi < maps.size(); ++mi) {
    const DirectionMap& m = maps[mi];
    const std::string label = rs.configs[static_cast<std::size_t>(m.config)].label;
    std::vector<MapReading>& readings = all[mi];
    for (const auto& q : m.points) readings.push_back(read_point(rs, m.config, q.point));
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      const MapPoint& q = m.points[i];
      const MapReading& r = readings[i];
      const SceneFacts& f = rs.points[static_cast<std::size_t>(q.point)].facts;
      csv.row({label, rs.points[static_cast<std::size_t>(q.point)].name, csv_num(q.tilt_deg), csv_num(q.gamma),
               csv_num(f.frequency_hz), csv_num(f.a_omega_m_s), r.call, r.left.call, csv_num(r.left.band.value),
               csv_num(r.left.band.lo), csv_num(r.left.band.hi), csv_num(r.left.j.value), r.right.call,
               csv_num(r.right.band.value), csv_num(r.right.band.lo), csv_num(r.right.band.hi), csv_num(r.right.j.value),
               csv_num(r.drag.value), csv_num(r.drag.lo), csv_num(r.drag.hi), csv_num(r.vertical.value), csv_num(r.vertical.lo),
               csv_num(r.vertical.hi), csv_num(r.heap.value), csv_num(r.heap.lo), csv_num(r.heap.hi), csv_num(r.flight.value),
               r.period ? std::to_string(r.period) : "", r.waves >= 0 ? std::to_string(r.waves) : "", std::to_string(r.seeds),
               csv_num(r.cycles), pooling_name(r.left.band.pooling)});
      points.rows.push_back({label, fmt(q.tilt_deg) + "°", fmt(q.gamma), r.call,
                             wall_text(r.left, direction_tally(rs, m.config, q.point, Wall::Left)),
                             wall_text(r.right, direction_tally(rs, m.config, q.point, Wall::Right)),
                             fmt_interval(r.drag), fmt_interval(r.vertical), fmt_interval(r.heap), fmt(r.flight.value),
                             r.period ? std::to_string(r.period) : "n/a",
                             r.waves >= 0 ? std::to_string(r.waves) + "/" + std::to_string(r.seeds) : "n/a",
                             fmt_coverage(r.seeds, r.cycles)});
    }
    fig.panels.push_back(map_panel(rs, m, readings, gp, "dmap" + std::to_string(panel_id++)));

    // Boundaries. The onset along Γ at vertical walls.
    std::string onset = "no vertical-wall points";
    const MapReading* below = nullptr;
    double below_gamma = kNaN;
    bool any_zero = false;
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      if (m.points[i].tilt_deg != 0) continue;
      any_zero = true;
      if (flows(readings[i].call)) {
        onset = below ? "between Γ " + fmt(below_gamma) + " (" + below->call + ") and " + fmt(m.points[i].gamma) + " (" +
                            readings[i].call + ")"
                      : "at or below Γ " + fmt(m.points[i].gamma) + " (the lowest measured: " + readings[i].call + ")";
        break;
      }
      below = &readings[i], below_gamma = m.points[i].gamma;
      onset = "no resolved flow up to Γ " + fmt(below_gamma);
    }
    if (!any_zero) onset = "no vertical-wall points";
    // At each Γ, the first outward lean whose call differs from the vertical walls'.
    std::set<double> gammas;
    for (const auto& q : m.points) gammas.insert(q.gamma);
    std::string changes;
    for (double g : gammas) {
      const MapReading* zero = nullptr;
      double prev_tilt = kNaN;
      std::string here;
      for (std::size_t i = 0; i < m.points.size(); ++i) {
        if (m.points[i].gamma != g || m.points[i].tilt_deg < 0) continue;
        if (m.points[i].tilt_deg == 0) {
          zero = &readings[i], prev_tilt = 0;
          continue;
        }
        if (!zero) break;
        if (readings[i].call != zero->call) {
          here = zero->call + " → " + readings[i].call + " between " + fmt(prev_tilt) + "° and " + fmt(m.points[i].tilt_deg) + "°";
          break;
        }
        prev_tilt = m.points[i].tilt_deg;
      }
      if (!zero) continue;
      if (here.empty()) here = zero->call + " at every measured outward lean";
      changes += (changes.empty() ? "" : "; ") + std::string("Γ ") + fmt(g) + ": " + here;
    }
    std::string reversed;
    int n_up = 0;
    for (std::size_t i = 0; i < m.points.size(); ++i)
      if (readings[i].call == "up" || readings[i].left.call == "up" || readings[i].right.call == "up") {
        reversed += (reversed.empty() ? "" : ", ") + std::string("θ ") + fmt(m.points[i].tilt_deg) + "°, Γ " + fmt(m.points[i].gamma) +
                    (readings[i].call == "up" ? "" : " (one wall)");
        ++n_up;
      }
    std::map<std::string, int> tally;
    for (const auto& r : readings) ++tally[r.call];
    std::string counts;
    for (const auto& [call, n] : tally) counts += (counts.empty() ? "" : ", ") + call + " " + std::to_string(n);
    bounds.rows.push_back({label, onset, changes.empty() ? "no outward leans" : changes, reversed.empty() ? "nowhere" : reversed,
                           counts + " of " + std::to_string(readings.size())});
    fig.findings.push_back("Direction map, " + label + " (" + std::to_string(readings.size()) + " points, θ " +
                           fmt(m.points.front().tilt_deg) + "° to " + fmt(m.points.back().tilt_deg) + "°): " + counts +
                           "; rolls reversed (up at the walls) " + (n_up ? "at " + reversed : "nowhere") +
                           "; the wall flow at vertical walls starts " + onset + ".");
    for (std::size_t i = 0; i < m.points.size(); ++i)
      by_config_tilt_gamma[{m.config, m.points[i].tilt_deg, m.points[i].gamma}] = &readings[i];
  }
  // Γ against a ω: points of a map's scene at another frequency, beside the map's point of the same
  // lean and Γ.
  Table velocity;
  velocity.caption = "Γ against the container's peak velocity a ω: points of a map's scene at another frequency, beside the "
                     "map's point of the same configuration, lean and Γ.";
  velocity.header = {"configuration", "θ", "Γ", "f [Hz] · a ω [m/s]", "direction there", "band (wall mean) there",
                     "map's f · a ω", "map's direction", "map's band"};
  for (const DirectionMap& m : maps) {
    const std::string fam = family_key(rs, m.points.front().point, true);
    const double f_map = rs.points[static_cast<std::size_t>(m.points.front().point)].facts.frequency_hz;
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      const SceneFacts& f = rs.points[static_cast<std::size_t>(p)].facts;
      if (!rs.has(m.config, p) || f.frequency_hz == f_map || family_key(rs, p, true) != fam) continue;
      const double tilt = f.tilt_deg();
      auto it = by_config_tilt_gamma.find({m.config, tilt, f.gamma});
      if (it == by_config_tilt_gamma.end()) continue;
      const MapReading here = read_point(rs, m.config, p);
      const SceneFacts& g = rs.points[static_cast<std::size_t>(m.points.front().point)].facts;
      velocity.rows.push_back({rs.configs[static_cast<std::size_t>(m.config)].label, fmt(tilt) + "°", fmt(f.gamma),
                               fmt(f.frequency_hz) + " · " + fmt(f.a_omega_m_s), here.call, fmt_interval(here.wall_mean_band),
                               fmt(f_map) + " · " + fmt(g.a_omega_m_s * f.gamma / g.gamma), it->second->call,
                               fmt_interval(it->second->wall_mean_band)});
    }
  }
  files.push_back({"direction_map.csv", csv.str()});
  fig.csv_files = {"direction_map.csv"};
  fig.tables.push_back(bounds);
  if (!velocity.rows.empty()) fig.tables.push_back(velocity);
  fig.tables.push_back(points);
  return fig;
}

}  // namespace shaker::report
