#include "report/work_precision_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shaker::report {

namespace {

struct Style {
  const char* colour;
  int filled, hollow, knob, knob_hollow;  // gnuplot point types
};

/// native black circles, Box2D self-convergence orange squares, model gap blue triangles (Okabe-Ito).
const Style kStyle[3] = {{"#000000", 7, 6, 13, 12}, {"#E69F00", 5, 4, 13, 12}, {"#0072B2", 9, 8, 13, 12}};
const char* kName[3] = {"native", "Box2D self", "Box2D gap"};

std::string gnum(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

std::string quoted_label(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? '\'' : c;
  return q + "\"";
}

}  // namespace

std::vector<Panel> work_precision_panels(const WpSet& s, const std::vector<WpComparison>& cs, const Gnuplot& gp) {
  std::vector<Panel> panels;
  const auto& obs = bed_observables();
  for (std::size_t k = 0; k < obs.size(); ++k) {
    const BedObsInfo& o = obs[k];
    Panel panel;
    panel.title = "work-precision: " + o.label;
    std::vector<std::pair<std::string, std::string>> data;
    std::ostringstream plot;
    bool any = false;
    auto clause = [&](const std::string& c) { plot << (plot.tellp() > 0 ? ", " : "") << c; };
    for (std::size_t ci = 0; ci < cs.size() && ci < 3; ++ci) {
      const WpComparison& c = cs[ci];
      if (!c.missing.empty()) continue;
      const Style& st = kStyle[ci];
      const double noise = c.noise[k] * o.shown_scale;
      std::vector<std::pair<double, double>> line, hollow;
      struct Knob {
        double x, y;
        std::string label;
        bool low;
      };
      std::vector<Knob> knobs;
      for (std::size_t r = 0; r < c.rows.size(); ++r) {
        const WpRun& w = s.runs[static_cast<std::size_t>(c.rows[r])];
        const double x = w.s_per_cycle, e = c.errors[r][k].value;
        if (!(x > 0) || !std::isfinite(e)) continue;
        const bool low = within_noise(e, c.noise[k]);
        const double y = low ? noise : e * o.shown_scale;
        if (!(y > 0)) continue;  // an exact zero has no place on a log axis
        const bool on_ladder = std::find(c.ladder.begin(), c.ladder.end(), c.rows[r]) != c.ladder.end();
        if (on_ladder) (low ? hollow : line).emplace_back(x, y);
        else knobs.push_back({x, y, w.ladder ? w.short_label + " seed " + w.rec->seed : w.short_label, low});
      }
      std::sort(line.begin(), line.end());
      const std::string pre = "c" + std::to_string(ci);
      auto points = [](const std::vector<std::pair<double, double>>& v) {
        std::ostringstream d;
        for (const auto& [x, y] : v) d << x << ' ' << y << '\n';
        return d.str();
      };
      const std::string col = std::string(" lc rgb '") + st.colour + "'";
      if (!line.empty()) {
        data.emplace_back(pre + "_l.dat", points(line));
        clause("'" + pre + "_l.dat' using 1:2 with linespoints lw 1.5 pt " + std::to_string(st.filled) + col + " title " +
               gp_quote(std::string(kName[ci]) + " ladder"));
      }
      if (!hollow.empty()) {
        data.emplace_back(pre + "_n.dat", points(hollow));
        clause("'" + pre + "_n.dat' using 1:2 with points pt " + std::to_string(st.hollow) + " ps 1.3" + col + " title " +
               gp_quote(std::string(kName[ci]) + " ≤ noise"));
      }
      // The knobs mostly share one x (the default steps per cycle): their labels are stacked beside
      // the points, lowest error lowest, so they stay readable.
      std::sort(knobs.begin(), knobs.end(), [](const Knob& a, const Knob& b) { return a.y < b.y; });
      for (std::size_t j = 0; j < knobs.size(); ++j) {
        const Knob& kb = knobs[j];
        const std::string file = pre + "_k" + std::to_string(j) + ".dat";
        std::ostringstream d;
        d << kb.x << ' ' << kb.y << ' ' << quoted_label(kb.label) << '\n';
        data.emplace_back(file, d.str());
        const double dy = 0.9 * (static_cast<double>(j) - 0.5 * static_cast<double>(knobs.size() - 1));
        clause("'" + file + "' using 1:2:3 with labels point pt " + std::to_string(kb.low ? st.knob_hollow : st.knob) + col +
               " offset char 1.2," + gnum(dy) + " left font ',7' tc rgb '" + st.colour + "' notitle");
      }
      any = any || !line.empty() || !hollow.empty() || !knobs.empty();
      if (noise > 0) clause(gnum(noise) + " with lines dt 2 lw 1.2" + col + " title " + gp_quote(std::string(kName[ci]) + " noise floor"));
    }
    if (!any) {
      panel.skipped = "no error to plot";
      panels.push_back(panel);
      continue;
    }
    std::ostringstream sc;
    sc << "set title " << gp_quote(panel.title) << "\nset logscale xy\nset xlabel 'wall time per simulated cycle [s]'\n"
       << "set ylabel " << gp_quote("error [" + o.shown_unit + "]") << "\nset format y '%g'\nset format x '%g'\n"
       << "set key below maxrows 3 font ',9'\nset grid\nset offsets graph 0.02, graph 0.02, graph 0.12, graph 0.05\nplot " << plot.str() << "\n";
    std::string err;
    auto svg = gp.render(sc.str(), data, 600, 520, &err);
    if (svg) panel.svg = inline_svg(*svg, "wp" + std::to_string(k) + "_");
    else panel.skipped = err;
    panels.push_back(panel);
  }
  return panels;
}

}  // namespace shaker::report
