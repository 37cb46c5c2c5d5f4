#include "report/fig_answer.h"

#include <sstream>

#include "report/answer_table.h"
#include "results/format.h"
#include "results/point_values.h"

namespace shaker::report {

Figure answer_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  Figure fig;
  fig.id = "answer";
  fig.title = "Wall-band flux against side-wall drag";
  Csv csv({"configuration", "point", "net_over_Mg", "net_over_Mg_lo", "net_over_Mg_hi", "band_flux_per_cycle",
           "band_flux_lo", "band_flux_hi"});
  std::vector<std::pair<std::string, std::string>> data;
  std::ostringstream plot;
  int k = 0, n_points = 0;
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c) {
    std::ostringstream d;
    int n = 0;
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      if (!rs.has(c, p) || !answer_point(rs.points[static_cast<std::size_t>(p)].facts)) continue;
      const Combined x = combined_over_weight(rs, c, p, block_quantity("wall_shear", "net_tangential_N"));
      const Combined y = mean_of({combined(rs, c, p, wall_quantity(Wall::Left, "band_flux_down_per_cycle")),
                                  combined(rs, c, p, wall_quantity(Wall::Right, "band_flux_down_per_cycle"))});
      if (!x.defined() || !y.defined()) continue;
      csv.row({rs.configs[static_cast<std::size_t>(c)].label, rs.points[static_cast<std::size_t>(p)].name, csv_num(x.value),
               csv_num(x.lo), csv_num(x.hi), csv_num(y.value), csv_num(y.lo), csv_num(y.hi)});
      auto lo = [](const Combined& v) { return v.has_interval() ? v.lo : v.value; };
      auto hi = [](const Combined& v) { return v.has_interval() ? v.hi : v.value; };
      d << x.value << ' ' << y.value << ' ' << lo(x) << ' ' << hi(x) << ' ' << lo(y) << ' ' << hi(y) << '\n';
      ++n;
    }
    if (!n) continue;
    n_points += n;
    const std::string file = "c" + std::to_string(k) + ".dat";
    data.emplace_back(file, d.str());
    plot << (k ? ", " : "plot ") << "'" << file << "' using 1:2:3:4:5:6 with xyerrorbars pt " << config_point_type(c)
         << " lc rgb '" << config_colour(c) << "' title " << gp_quote(rs.configs[static_cast<std::size_t>(c)].label);
    ++k;
  }
  files.push_back({"answer_figure.csv", csv.str()});
  fig.csv_files.push_back("answer_figure.csv");
  fig.caption =
      "One point per configuration and scene point: x = net side-wall drag (cycle-mean, positive upward on the bed) in "
      "bed weights, y = wall-band flux (particles per cycle crossing the 3 d wall band downward, mean of the two walls; "
      "docs/observables.md §4), each with its 95 % interval combined over seeds. Down-flow at the walls is y > 0.";
  if (!n_points) {
    fig.empty_reason = "no runs with both a wall-band flux and a side-wall drag (records written before the wall band)";
    return fig;
  }
  Panel panel;
  panel.title = fig.title;
  std::ostringstream s;
  s << "set title " << gp_quote(panel.title) << "\nset xlabel 'net side-wall drag / (M g)  (negative: downward)'\n"
    << "set ylabel 'wall-band flux [particles/cycle, down > 0]'\nset key below maxrows 4 box opaque font ',9'\n"
    << "set xzeroaxis lt -1\nset yzeroaxis lt -1\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
    << plot.str() << "\n";
  std::string err;
  auto svg = gp.render(s.str(), data, 640, 520, &err);
  if (svg) panel.svg = inline_svg(*svg, "ans_");
  else panel.skipped = err;
  fig.panels.push_back(panel);
  return fig;
}

}  // namespace shaker::report
