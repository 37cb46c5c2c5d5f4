#include "report/fig_sweeps.h"

#include <cmath>
#include <sstream>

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
};

/// One panel: each series with error bars (yerrorlines), in its configuration's colour.
Panel plot_axis(const Axis& a, const std::string& id, const Gnuplot& gp) {
  Panel panel;
  panel.title = a.panel;
  std::vector<std::pair<std::string, std::string>> data;
  std::ostringstream plot;
  int k = 0;
  for (const auto& s : a.series) {
    std::ostringstream d;
    int n = 0;
    for (const auto& p : s.points) {
      if (!p.y.defined()) continue;
      const double lo = p.y.has_interval() ? p.y.lo : p.y.value, hi = p.y.has_interval() ? p.y.hi : p.y.value;
      d << p.x << ' ' << p.y.value << ' ' << lo << ' ' << hi << '\n';
      ++n;
    }
    if (!n) continue;
    const std::string file = "s" + std::to_string(k) + ".dat";
    data.emplace_back(file, d.str());
    bool distinct = a.lines;
    for (std::size_t i = 1; i < s.points.size() && distinct; ++i) distinct = s.points[i].x != s.points[i - 1].x;
    plot << (k ? ", " : "plot ") << "'" << file << "' using 1:2:3:4 with " << (distinct ? "yerrorlines" : "yerrorbars")
         << " lw 1.5 pt " << (5 + 2 * (k % 4))
         << " lc rgb '" << config_colour(s.config) << "' title " << gp_quote(s.label);
    ++k;
  }
  if (!k) {
    panel.skipped = "no defined values to plot";
    return panel;
  }
  if (!a.guide.empty()) plot << ", " << a.guide << " with lines dt 2 lc rgb '#777777' title " << gp_quote(a.guide_title);
  std::ostringstream s;
  s << "set title " << gp_quote(a.panel) << "\nset xlabel " << gp_quote(a.xlabel) << "\nset ylabel " << gp_quote(a.ylabel)
    << "\nset key top left box opaque\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n" << plot.str() << "\n";
  std::string err;
  auto svg = gp.render(s.str(), data, 560, 400, &err);
  if (svg) panel.svg = inline_svg(*svg, id + "_");
  else panel.skipped = err;
  return panel;
}

std::string alpha_text(const ResultSet& rs, int p) { return csv_num(rs.points[static_cast<std::size_t>(p)].facts.alpha()); }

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

}  // namespace shaker::report
