#include "report/fig_sweeps.h"

#include <cmath>
#include <functional>
#include <sstream>

#include "report/lean_fit_table.h"
#include "results/format.h"
#include "results/point_values.h"
#include "results/sweep_series.h"

namespace shaker::report {

namespace {

struct Axis {
  std::string panel, xlabel, ylabel;
  std::vector<Series> series;
  std::string guide;  ///< gnuplot expression of the paper's value (drawn dashed), may be empty
  std::string guide_title;
  bool lines = true;  ///< join a series' points (only when its x values are distinct)
  std::string key = "top left";  ///< where the legend sits (gnuplot "set key" position)
  std::string yrange;            ///< gnuplot "[lo:hi]", empty: gnuplot's own
  double y_min = -INFINITY;      ///< a physical bound (w/d >= 0): error bars are cut there and marked
};

/// The series of `a` with the configuration and family of `s` (another panel's), or nullptr.
const Series* same_series(const Axis& a, const Series& s) {
  for (const auto& o : a.series)
    if (o.config == s.config && o.family == s.family) return &o;
  return nullptr;
}

/// One panel: each series with error bars (yerrorlines), in its configuration's colour.
Panel plot_axis(const Axis& a, const std::string& id, const Gnuplot& gp) {
  Panel panel;
  panel.title = a.panel;
  std::vector<std::pair<std::string, std::string>> data;
  std::ostringstream plot;
  int k = 0;
  std::ostringstream clipped;
  for (const auto& s : a.series) {
    std::ostringstream d;
    int n = 0;
    for (const auto& p : s.points) {
      if (!p.y.defined()) continue;
      double lo = p.y.has_interval() ? p.y.lo : p.y.value;
      const double hi = p.y.has_interval() ? p.y.hi : p.y.value;
      if (lo < a.y_min) lo = a.y_min, clipped << p.x << ' ' << a.y_min << '\n';
      d << p.x << ' ' << p.y.value << ' ' << lo << ' ' << hi << '\n';
      ++n;
    }
    if (!n) continue;
    const std::string file = "s" + std::to_string(k) + ".dat";
    data.emplace_back(file, d.str());
    bool distinct = a.lines;
    for (std::size_t i = 1; i < s.points.size() && distinct; ++i) distinct = s.points[i].x != s.points[i - 1].x;
    plot << (k ? ", " : "plot ") << "'" << file << "' using 1:2:3:4 with " << (distinct ? "yerrorlines" : "yerrorbars")
         << " lw 1.5 pt " << config_point_type(s.config) << " dt " << config_dash(s.config) << " lc rgb '"
         << config_colour(s.config) << "' title " << gp_quote(s.label);
    ++k;
  }
  if (!k) {
    panel.skipped = "no defined values to plot";
    return panel;
  }
  if (!a.guide.empty()) plot << ", " << a.guide << " with lines dt 2 lc rgb '#777777' title " << gp_quote(a.guide_title);
  if (!clipped.str().empty()) {
    data.emplace_back("clipped.dat", clipped.str());
    plot << ", 'clipped.dat' using 1:2 with points pt 8 ps 1.6 lc rgb '#777777' title "
         << gp_quote("interval cut at " + fmt(a.y_min) + " (physical bound)");
  }
  std::ostringstream s;
  s << "set title " << gp_quote(a.panel) << "\nset xlabel " << gp_quote(a.xlabel) << "\nset ylabel " << gp_quote(a.ylabel)
    << "\nset key " << a.key << " box opaque\n" << (a.yrange.empty() ? "" : "set yrange " + a.yrange + "\n") << "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n" << plot.str() << "\n";
  std::string err;
  auto svg = gp.render(s.str(), data, 560, 400, &err);
  if (svg) panel.svg = inline_svg(*svg, id + "_");
  else panel.skipped = err;
  return panel;
}

std::string alpha_text(const ResultSet& rs, int p) { return csv_num(rs.points[static_cast<std::size_t>(p)].facts.alpha()); }

/// The first angle above 0 at which y(θ) reaches `level` going outward, by linear interpolation
/// between the neighbouring measured angles; NaN when it does not within the range. `pick` reads
/// the value, the lower or the upper bound of a point.
double first_crossing(const Series& s, double level, const std::function<double(const Combined&)>& pick) {
  const SeriesPoint* prev = nullptr;
  for (const auto& p : s.points) {
    if (!(p.x >= 0) || !p.y.defined()) continue;
    const double y = pick(p.y);
    if (!std::isfinite(y)) continue;
    if (prev) {
      const double y0 = pick(prev->y);
      if ((y0 - level) * (y - level) <= 0 && y0 != y) return prev->x + (level - y0) / (y - y0) * (p.x - prev->x);
    }
    prev = &p;
  }
  return kNaN;
}

/// "3.4 [2.9, 3.9]°" from the crossings of the value and of the two bounds (the interval is the
/// range of the bounds' crossings; an open end when a bound does not cross within the range).
std::string crossing_text(const Series& s, double level) {
  const double v = first_crossing(s, level, [](const Combined& c) { return c.value; });
  if (!std::isfinite(v)) return "none in the range";
  const double a = first_crossing(s, level, [](const Combined& c) { return c.has_interval() ? c.lo : kNaN; });
  const double b = first_crossing(s, level, [](const Combined& c) { return c.has_interval() ? c.hi : kNaN; });
  auto end = [](double x, const char* open) { return std::isfinite(x) ? fmt(x) : std::string(open); };
  double lo = std::isfinite(a) && std::isfinite(b) ? std::min(a, b) : std::isfinite(a) ? a : b;
  double hi = std::isfinite(a) && std::isfinite(b) ? std::max(a, b) : kNaN;
  if (std::isfinite(lo)) lo = std::min(lo, v);  // noisy bounds need not bracket the value's crossing
  if (std::isfinite(hi)) hi = std::max(hi, v);
  return fmt(v) + "° [" + end(lo, "0") + ", " + end(hi, "beyond the range") + "]";
}

}  // namespace

Figure width_depth_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  Figure fig;
  fig.id = "fig2";
  // The paper's Fig. 2 separates the regimes α ≤ 0.2 (non-interacting cells) and α > 0.2.
  const PointGroup regime = [&](int, int p) { return alpha_regime(rs.points[static_cast<std::size_t>(p)].facts); };
  fig.title = "Fig. 2: boundary-layer width against container width, cell height against bed depth";
  Axis width{"w/d against W/d", "W/d", "w/d (mean of the walls with a cell)",
             sweep_series(rs, geometry_fields(),
                          [&](int, int p) { return rs.points[static_cast<std::size_t>(p)].facts.W_over_d; },
                          [&](int c, int p) { return cell_quantity_wall_mean(rs, c, p, "w_over_d"); }, 2, regime),
             "10", "paper: w ≈ 10 d for α ≤ 0.2"};
  Axis depth{"h/d against H/d", "H/d (measured settled depth)", "h/d (mean of the walls with a cell)",
             sweep_series(rs, geometry_fields(),
                          [&](int c, int p) {
                            double h = measured_H_over_d(rs, c, p);
                            return std::isfinite(h) ? h : rs.points[static_cast<std::size_t>(p)].facts.H_nominal_over_d;
                          },
                          [&](int c, int p) { return cell_quantity_wall_mean(rs, c, p, "h_over_d"); }, 2, regime),
             "0.86*x", "paper: h ≈ 0.86 H", false};
  width.y_min = depth.y_min = 0;  // a width and a height are not negative: a long error bar is cut at 0

  Csv wcsv({"configuration", "series", "point", "W_over_d", "H_over_d", "alpha", "w_over_d", "lo", "hi", "seeds", "cycles",
            "direction_left", "direction_right"});
  for (const auto& s : width.series)
    for (const auto& p : s.points)
      wcsv.row({rs.configs[static_cast<std::size_t>(s.config)].label, s.family, rs.points[static_cast<std::size_t>(p.point)].name,
                csv_num(p.x), csv_num(rs.points[static_cast<std::size_t>(p.point)].facts.H_nominal_over_d), alpha_text(rs, p.point),
                csv_num(p.y.value), csv_num(p.y.lo), csv_num(p.y.hi), std::to_string(p.y.seeds), csv_num(p.y.cycles),
                combined_direction(rs, s.config, p.point, Wall::Left), combined_direction(rs, s.config, p.point, Wall::Right)});
  Csv dcsv({"configuration", "series", "point", "H_over_d", "H_nominal_over_d", "W_over_d", "alpha", "h_over_d", "lo", "hi",
            "seeds", "cycles", "direction_left", "direction_right"});
  for (const auto& s : depth.series)
    for (const auto& p : s.points)
      dcsv.row({rs.configs[static_cast<std::size_t>(s.config)].label, s.family, rs.points[static_cast<std::size_t>(p.point)].name,
                csv_num(p.x), csv_num(rs.points[static_cast<std::size_t>(p.point)].facts.H_nominal_over_d),
                csv_num(rs.points[static_cast<std::size_t>(p.point)].facts.W_over_d), alpha_text(rs, p.point),
                csv_num(p.y.value), csv_num(p.y.lo), csv_num(p.y.hi), std::to_string(p.y.seeds), csv_num(p.y.cycles),
                combined_direction(rs, s.config, p.point, Wall::Left), combined_direction(rs, s.config, p.point, Wall::Right)});
  files.push_back({"fig2_width.csv", wcsv.str()});
  files.push_back({"fig2_depth.csv", dcsv.str()});
  fig.csv_files = {"fig2_width.csv", "fig2_depth.csv"};
  fig.caption = "w and h from the convection cell centres (walls with a significant cell only; the mean of the walls), "
                "combined over seeds; error bars: 95 % intervals. Series: per configuration, the scene points that differ "
                "only in the container geometry, split by the paper's regimes α ≤ 0.2 and α > 0.2. Dashed: the paper's values.";
  if (width.series.empty() && depth.series.empty()) {
    fig.empty_reason = "no runs for this figure (no configuration has a sweep of the container width or the bed depth)";
    return fig;
  }
  for (Axis* a : {&width, &depth}) {
    if (a->series.empty()) {
      fig.panels.push_back({a->panel, "", "no runs for this figure (no sweep along " + a->xlabel + ")"});
      continue;
    }
    fig.panels.push_back(plot_axis(*a, a == &width ? "f2w" : "f2h", gp));
  }
  return fig;
}

Figure amplitude_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  Figure fig;
  fig.id = "fig3";
  fig.title = "Fig. 3: boundary-layer flux J/(w/d) against the vibration amplitude and velocity";
  auto y = [&](int c, int p) { return cell_quantity_wall_mean(rs, c, p, "J_over_w_d"); };
  Axis amp{"J/(w/d) against a/d", "a/d", "J/(w/d) [particles/cycle]",
           sweep_series(rs, amplitude_fields(), [&](int, int p) { return rs.points[static_cast<std::size_t>(p)].facts.a_over_d; }, y),
           "", ""};
  Axis vel{"J/(w/d) against a ω", "a ω [m/s]", "J/(w/d) [particles/cycle]",
           sweep_series(rs, amplitude_frequency_fields(),
                        [&](int, int p) { return rs.points[static_cast<std::size_t>(p)].facts.a_omega_m_s; }, y),
           "", ""};
  Csv csv({"panel", "configuration", "series", "point", "a_over_d", "a_omega_m_s", "frequency_hz", "gamma", "J_over_w_d", "lo",
           "hi", "seeds", "cycles", "J_per_cycle_wall_mean", "direction_left", "direction_right"});
  for (const Axis* a : {&amp, &vel})
    for (const auto& s : a->series)
      for (const auto& p : s.points) {
        const SceneFacts& f = rs.points[static_cast<std::size_t>(p.point)].facts;
        csv.row({a == &amp ? "a_over_d" : "a_omega", rs.configs[static_cast<std::size_t>(s.config)].label, s.family,
                 rs.points[static_cast<std::size_t>(p.point)].name, csv_num(f.a_over_d), csv_num(f.a_omega_m_s),
                 csv_num(f.frequency_hz), csv_num(f.gamma), csv_num(p.y.value), csv_num(p.y.lo), csv_num(p.y.hi),
                 std::to_string(p.y.seeds), csv_num(p.y.cycles), csv_num(wall_mean(rs, s.config, p.point, "J_per_cycle").value),
                 combined_direction(rs, s.config, p.point, Wall::Left), combined_direction(rs, s.config, p.point, Wall::Right)});
      }
  files.push_back({"fig3_amplitude.csv", csv.str()});
  fig.csv_files = {"fig3_amplitude.csv"};
  fig.caption = "J/(w/d) of the walls with a significant cell, combined over seeds (a point without a cell at either wall "
                "has no w and is not drawn; its J is in the CSV). Error bars: 95 % intervals.";
  if (amp.series.empty() && vel.series.empty()) {
    fig.empty_reason = "no runs for this figure (no configuration has a sweep of the vibration amplitude)";
    return fig;
  }
  for (const Axis* a : {&amp, &vel}) {
    if (a->series.empty()) {
      fig.panels.push_back({a->panel, "", "no runs for this figure (no sweep along " + a->xlabel + ")"});
      continue;
    }
    fig.panels.push_back(plot_axis(*a, a == &amp ? "f3a" : "f3v", gp));
  }
  return fig;
}

Figure inclined_walls_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  Figure fig;
  fig.id = "inclined";
  fig.title = "Inclined side walls: wall-band displacement and side-wall drag against the walls' lean";
  auto tilt = [&](int, int p) { return rs.points[static_cast<std::size_t>(p)].facts.tilt_deg(); };
  const Quantity net = block_quantity("wall_shear", "net_tangential_N");
  Axis band{"signed wall-band displacement against the lean", "lean of both side walls θ [deg] (positive: outward)",
            "band displacement, relative to its rows [d/cycle] (< 0: down)",
            sweep_series(rs, wall_tilt_fields(), tilt,
                         [&](int c, int p) { return wall_mean(rs, c, p, "band_dy_rel_over_d_per_cycle"); }),
            "0", "zero"};
  Axis drag{"net side-wall drag against the lean", "lean of both side walls θ [deg] (positive: outward)",
            "net force along the walls / M g (< 0: down on the bed)",
            sweep_series(rs, wall_tilt_fields(), tilt, [&](int c, int p) { return combined_over_weight(rs, c, p, net); }),
            "0", "zero"};
  const Quantity heap_q = block_quantity("surface_profile", "heap_over_d");
  Axis heap{"the free surface's heap against the lean", "lean of both side walls θ [deg] (positive: outward)",
            "centre's surface above the walls' [d] (> 0: a heap)",
            sweep_series(rs, wall_tilt_fields(), tilt, [&](int c, int p) { return combined(rs, c, p, heap_q); }), "0",
            "flat"};
  // This figure is the Table 1 shaking (a/d = 1 at 20 Hz, Γ = 1.61): lean series at other Γ belong to
  // the direction map (report/direction_map.h), and one fit of every run must not mix them.
  auto table1_shaking = [&](const Series& se) {
    for (const auto& p : se.points) {
      const SceneFacts& f = rs.points[static_cast<std::size_t>(p.point)].facts;
      if (!(std::abs(f.a_over_d - 1) < 0.01) || f.frequency_hz != 20) return false;
    }
    return true;
  };
  for (Axis* a : {&band, &drag, &heap}) std::erase_if(a->series, [&](const Series& se) { return !table1_shaking(se); });
  Csv csv({"configuration", "point", "tilt_deg", "band_left_d_per_cycle", "band_left_lo", "band_left_hi", "band_right_d_per_cycle",
           "band_right_lo", "band_right_hi", "direction_left", "direction_right", "net_drag_over_Mg", "net_drag_lo",
           "net_drag_hi", "down_up_ratio", "measured_H_over_d", "compaction_share_left_per_cycle", "onsets_total_per_cycle",
           "onsets_rising_per_cycle", "onsets_falling_per_cycle", "onsets_impact_per_cycle", "onsets_resting_per_cycle",
           "heap_over_d", "heap_lo", "heap_hi", "seeds", "cycles"});
  for (const auto& s : band.series)
    for (const auto& p : s.points) {
      const int c = s.config, q = p.point;
      const Combined l = combined(rs, c, q, wall_quantity(Wall::Left, "band_dy_rel_over_d_per_cycle"));
      const Combined r = combined(rs, c, q, wall_quantity(Wall::Right, "band_dy_rel_over_d_per_cycle"));
      const Combined d = combined_over_weight(rs, c, q, net);
      const Combined h = combined(rs, c, q, heap_q);
      auto value = [&](const Quantity& qq) { return csv_num(combined(rs, c, q, qq).value); };
      csv.row({rs.configs[static_cast<std::size_t>(c)].label, rs.points[static_cast<std::size_t>(q)].name, csv_num(p.x),
               csv_num(l.value), csv_num(l.lo), csv_num(l.hi), csv_num(r.value), csv_num(r.lo), csv_num(r.hi),
               combined_direction(rs, c, q, Wall::Left), combined_direction(rs, c, q, Wall::Right), csv_num(d.value),
               csv_num(d.lo), csv_num(d.hi), value(block_quantity("wall_shear", "down_up_ratio")),
               csv_num(measured_H_over_d(rs, c, q)), value(wall_quantity(Wall::Left, "compaction_share_per_cycle")),
               value(block_quantity("wall_contacts", "onsets_total_per_cycle")),
               value(block_quantity("wall_contacts", "onsets_rising_per_cycle")),
               value(block_quantity("wall_contacts", "onsets_falling_per_cycle")),
               value(block_quantity("wall_contacts", "onsets_impact_per_cycle")),
               value(block_quantity("wall_contacts", "onsets_resting_per_cycle")), csv_num(h.value), csv_num(h.lo),
               csv_num(h.hi), std::to_string(l.seeds), csv_num(l.cycles)});
    }
  files.push_back({"inclined_walls.csv", csv.str()});
  fig.csv_files = {"inclined_walls.csv"};
  // Where the rolls stop or reverse, per series with a vertical-wall point and an outward lean.
  Table angles;
  angles.caption = "Where the wall-band flow stops or reverses as the walls lean outward (θ > 0): the first lean at "
                   "which the wall-mean band displacement reaches a tenth of its vertical-wall value (the rolls stop), "
                   "by linear interpolation between neighbouring measured leans, the interval where its 95 % bounds "
                   "cross the same level (only where the vertical wall's interval excludes zero); the first measured "
                   "lean whose interval lies wholly above zero (a reversal: up at the walls); and the lean at which the "
                   "net side-wall drag changes sign.";
  angles.header = {"configuration", "band at θ = 0 [d/cycle]", "stops (a tenth) at", "reverses at", "drag changes sign at",
                   "heap [d]: θ = 0 → largest lean", "leans measured"};
  for (const auto& s : band.series) {
    const SeriesPoint* zero = nullptr;
    int outward = 0;
    for (const auto& p : s.points) {
      if (p.x == 0 && p.y.defined()) zero = &p;
      outward += p.x > 0;
    }
    if (!zero || !outward) continue;
    const Series* d = same_series(drag, s);
    std::string reverses = "none in the range";
    for (const auto& p : s.points)
      if (p.x > 0 && p.y.has_interval() && p.y.lo * zero->y.value < 0 && p.y.hi * zero->y.value < 0) {
        reverses = fmt(p.x) + "°";
        break;
      }
    const bool flows = zero->y.has_interval() && zero->y.lo * zero->y.hi > 0;
    // The surface at the vertical walls and at the largest lean that measured it.
    const SeriesPoint *h0 = nullptr, *hl = nullptr;
    if (const Series* hs = same_series(heap, s))
      for (const auto& p : hs->points) {
        if (!p.y.defined()) continue;
        if (p.x == 0) h0 = &p;
        if (p.x > 0 && (!hl || p.x > hl->x)) hl = &p;
      }
    std::string heaps = "not measured";
    if (h0 || hl)
      heaps = (h0 ? fmt_interval(h0->y) : std::string("n/a")) + " → " +
              (hl ? fmt_interval(hl->y) + " (" + fmt(hl->x) + "°)" : std::string("n/a"));
    angles.rows.push_back({s.label, fmt_interval(zero->y),
                           flows ? crossing_text(s, 0.1 * zero->y.value) : "no flow at θ = 0 (interval contains 0)", reverses,
                           d ? crossing_text(*d, 0.0) : "n/a", heaps, std::to_string(s.points.size())});
  }
  if (!angles.rows.empty()) fig.tables.push_back(angles);
  const std::vector<LeanFit> fits = lean_fits(band.series, rs);
  if (Table fit = lean_fit_table(fits, files); !fit.rows.empty()) {
    fig.tables.push_back(fit);
    fig.csv_files.push_back("inclined_fit.csv");
    double largest = 0;
    for (const auto& s : band.series)
      for (const auto& p : s.points) largest = std::max(largest, p.x);
    if (std::string f = lean_fit_finding(fits, largest); !f.empty()) fig.findings.push_back(f);
  }
  fig.caption = "Both side walls leaning by θ from the vertical (positive outward: the container wider at the top; the floor "
                "keeps its width), Table 1 otherwise. Left: the wall-band displacement (docs/observables.md, convection), the "
                "mean of the two walls, negative when the particles at the walls go down; right: the net force of both walls "
                "along them, in bed weights; third: the free surface's heap at phase 0 (docs/observables.md, surface_profile), "
                "the middle third's surface above the walls', in d (points without it were measured before the surface "
                "observable). Error bars: 95 % intervals. inclined_walls.csv adds each wall, the directions, the bed's "
                "measured depth, its compaction, the heap and the wall-collision onsets by window.";
  if (band.series.empty()) {
    fig.empty_reason = "no runs for this figure (no configuration has a sweep of the side walls' lean)";
    return fig;
  }
  band.key = drag.key = "bottom right";  // the curves run from the lower left to near zero on the right
  // Room below the flows for the legend (six series with the stopping-rule runs).
  band.yrange = "[-0.3:0.04]";
  // A bed wedged between inward-leaning walls (Box2D's rigid contacts) carries a standing load of
  // several bed weights that would flatten every other curve: the panel shows [-0.1, 0.06] M g and
  // the caption says which points lie beyond it.
  drag.yrange = "[-0.1:0.06]";
  std::string beyond;
  for (const auto& s : drag.series)
    for (const auto& p : s.points)
      if (p.y.defined() && (p.y.value < -0.1 || p.y.value > 0.06))
        beyond += (beyond.empty() ? "" : "; ") + s.label + " at " + fmt(p.x) + "°: " + fmt(p.y.value) + " M g";
  if (!beyond.empty()) fig.caption += " Beyond the drag panel's range: " + beyond + ".";
  fig.panels.push_back(plot_axis(band, "fia", gp));
  fig.panels.push_back(plot_axis(drag, "fib", gp));
  bool any_heap = false;
  for (const auto& hs : heap.series)
    for (const auto& p : hs.points) any_heap = any_heap || p.y.defined();
  if (any_heap) {
    heap.key = "top right";
    heap.yrange = "[-1:5]";  // room above the heaps of inward-leaning walls for the legend
    fig.panels.push_back(plot_axis(heap, "fic", gp));
  }
  return fig;
}

}  // namespace shaker::report
