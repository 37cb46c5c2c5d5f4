#include "report/fig_displacement.h"

#include "report/point_title.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "results/format.h"
#include "results/point_values.h"

namespace shaker::report {

namespace {

struct Bin {
  double x = 0, y = 0;  ///< centre (m)
  double n = 0, sdx = 0, sdy = 0, se2x = 0, se2y = 0;  ///< sums over seeds: n, n dx, n dy, n^2 se^2
};

struct Field {
  bool present = false;
  int seeds = 0;
  double cycles = 0, d = kNaN;
  std::map<std::pair<int, int>, Bin> bins;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}

double to_num(const std::string& s) {
  if (s.empty()) return kNaN;
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    return kNaN;
  }
}

/// Adds one run's displacement_field.csv; false when the file is missing or malformed.
bool add_run(const RunRecord& run, Field& f) {
  const nlohmann::json* b = block_of(run.result, "displacement_field");
  if (!b) return false;
  std::string name = b->contains("file") && (*b)["file"].is_string() ? (*b)["file"].get<std::string>() : "displacement_field.csv";
  std::ifstream in(run.dir() / name);
  std::string line;
  if (!in || !std::getline(in, line)) return false;
  auto head = split(line);
  auto col = [&](const char* k) {
    auto it = std::find(head.begin(), head.end(), k);
    return it == head.end() ? -1 : static_cast<int>(it - head.begin());
  };
  const int ix = col("ix"), iy = col("iy"), x = col("x_m"), y = col("y_m"), n = col("n"), dx = col("dx_m"),
            dy = col("dy_m"), sx = col("se_dx_m"), sy = col("se_dy_m");
  if (ix < 0 || iy < 0 || x < 0 || y < 0 || n < 0 || dx < 0 || dy < 0) return false;
  while (std::getline(in, line)) {
    auto c = split(line);
    auto at = [&](int k) { return k >= 0 && k < static_cast<int>(c.size()) ? to_num(c[static_cast<std::size_t>(k)]) : kNaN; };
    const double cn = at(n);
    if (!(cn > 0) || !std::isfinite(at(dx)) || !std::isfinite(at(dy))) continue;
    Bin& bin = f.bins[{static_cast<int>(at(ix)), static_cast<int>(at(iy))}];
    bin.x = at(x);
    bin.y = at(y);
    bin.n += cn;
    bin.sdx += cn * at(dx);
    bin.sdy += cn * at(dy);
    const double ex = at(sx), ey = at(sy);
    bin.se2x += std::isfinite(ex) ? cn * cn * ex * ex : 0;
    bin.se2y += std::isfinite(ey) ? cn * cn * ey * ey : 0;
  }
  f.present = true;
  ++f.seeds;
  f.cycles += b->contains("cycles") && (*b)["cycles"].is_number() ? (*b)["cycles"].get<double>() : 0;
  double d = number_at(run.result, "/observables/displacement_field/d_mean_m");
  if (std::isfinite(d) && d > 0) f.d = d;
  return true;
}

/// Bins drawn: visited by at least half a particle per measured cycle (sparser bins near the free
/// surface carry a few noisy displacements that would dominate the arrow scale).
bool drawn(const Bin& b, const Field& f) { return b.n >= 0.5 * f.cycles; }

}  // namespace

Figure displacement_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  Figure fig;
  fig.id = "fig1";
  fig.title = "Fig. 1: displacement per cycle";
  const int nc = static_cast<int>(rs.configs.size()), np = static_cast<int>(rs.points.size());
  std::map<std::pair<int, int>, Field> fields;
  for (int c = 0; c < nc; ++c)
    for (int p = 0; p < np; ++p) {
      Field f;
      for (int i : rs.runs_at(c, p)) add_run(rs.runs[static_cast<std::size_t>(i)], f);
      if (f.present) {
        if (!std::isfinite(f.d)) f.d = rs.points[static_cast<std::size_t>(p)].facts.d_m;
        fields[{c, p}] = std::move(f);
      }
    }
  if (fields.empty()) {
    fig.empty_reason = "no runs for this figure (no displacement_field in the inputs)";
    return fig;
  }
  for (int c = 0; c < nc; ++c) {
    Csv csv({"point", "ix", "iy", "x_over_d", "y_over_d", "n", "dx_over_d_per_cycle", "dy_over_d_per_cycle",
             "se_dx_over_d", "se_dy_over_d", "seeds", "cycles"});
    bool any = false;
    for (int p = 0; p < np; ++p) {
      auto it = fields.find({c, p});
      if (it == fields.end()) continue;
      any = true;
      const Field& f = it->second;
      for (const auto& [k, b] : f.bins)
        csv.row({rs.points[static_cast<std::size_t>(p)].name, std::to_string(k.first), std::to_string(k.second),
                 csv_num(b.x / f.d), csv_num(b.y / f.d), csv_num(b.n), csv_num(b.sdx / b.n / f.d), csv_num(b.sdy / b.n / f.d),
                 csv_num(std::sqrt(b.se2x) / b.n / f.d), csv_num(std::sqrt(b.se2y) / b.n / f.d), std::to_string(f.seeds),
                 csv_num(f.cycles)});
    }
    if (!any) continue;
    const std::string name = "fig1_displacement_" + file_label(rs.configs[static_cast<std::size_t>(c)].label) + ".csv";
    files.push_back({name, csv.str()});
    fig.csv_files.push_back(name);
  }

  // Points drawn: those with fields on the most configurations first.
  std::vector<std::pair<int, int>> order;  // (-configs, point)
  for (int p = 0; p < np; ++p) {
    int k = 0;
    for (int c = 0; c < nc; ++c) k += fields.count({c, p}) ? 1 : 0;
    if (k) order.emplace_back(-k, p);
  }
  std::sort(order.begin(), order.end());
  int shown = 0;
  for (const auto& [negk, p] : order) {
    if (shown++ == kMaxPlottedPoints) break;
    const ScenePoint& pt = rs.points[static_cast<std::size_t>(p)];
    // One arrow scale for all configurations of the point, so lengths compare across panels: the
    // 95th percentile of the drawn displacements becomes 1.8 d (a bin is 2 d).
    std::vector<double> mags;
    double ymax = 0, xmax = pt.facts.W_over_d;
    for (int c = 0; c < nc; ++c) {
      auto it = fields.find({c, p});
      if (it == fields.end()) continue;
      for (const auto& [k, b] : it->second.bins) {
        if (!drawn(b, it->second)) continue;
        mags.push_back(std::hypot(b.sdx, b.sdy) / b.n / it->second.d);
        ymax = std::max(ymax, b.y / it->second.d + 1);
        if (!std::isfinite(pt.facts.W_over_d)) xmax = std::isfinite(xmax) ? std::max(xmax, b.x / it->second.d + 1) : b.x / it->second.d + 1;
      }
    }
    std::sort(mags.begin(), mags.end());
    const double ref = mags.empty() ? 0 : mags[std::min(mags.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(mags.size())))];
    const double scale = ref > 0 ? 1.8 / ref : 1;
    for (int c = 0; c < nc; ++c) {
      auto it = fields.find({c, p});
      if (it == fields.end()) continue;
      const Field& f = it->second;
      Panel panel;
      panel.title = point_title(pt) + " — " + rs.configs[static_cast<std::size_t>(c)].label + " (" + fmt_coverage(f.seeds, f.cycles) + ")";
      std::ostringstream data;
      int arrows = 0;
      for (const auto& [k, b] : f.bins) {
        if (!drawn(b, f)) continue;
        data << b.x / f.d << ' ' << b.y / f.d << ' ' << scale * b.sdx / b.n / f.d << ' ' << scale * b.sdy / b.n / f.d << '\n';
        ++arrows;
      }
      if (!arrows) {
        panel.skipped = "no bin visited often enough to draw";
        fig.panels.push_back(panel);
        continue;
      }
      std::ostringstream s;
      s << "set title " << gp_quote(panel.title) << "\nset xlabel 'x/d'\nset ylabel 'y/d'\nset size ratio -1\n"
        << "set xrange [0:" << (std::isfinite(xmax) ? xmax : 1) << "]\nset yrange [0:" << std::max(ymax, 1.0) << "]\n"
        << "unset key\nplot 'field.dat' using 1:2:3:4 with vectors head filled size 0.35,20 lc rgb '"
        << config_colour(c) << "'\n";
      const double aspect = std::isfinite(xmax) && xmax > 0 ? ymax / xmax : 0.5;
      const int h = std::clamp(static_cast<int>(460 * aspect) + 90, 200, 640);
      std::string err;
      auto svg = gp.render(s.str(), {{"field.dat", data.str()}}, 460, h, &err);
      if (svg) panel.svg = inline_svg(*svg, "f1p" + std::to_string(p) + "c" + std::to_string(c) + "_");
      else panel.skipped = err;
      fig.panels.push_back(panel);
    }
    char b[160];
    std::snprintf(b, sizeof b, "%s: arrows are the mean displacement per cycle × %.3g (the 95th percentile, %.3g d/cycle, drawn as 1.8 d). ",
                  pt.name.c_str(), scale, ref);
    fig.caption += b;
  }
  fig.caption += "Container frame, combined over seeds (sample-weighted per 2 d × 2 d bin); bins visited by fewer than "
                 "0.5 particles per cycle are not drawn.";
  if (static_cast<int>(order.size()) > kMaxPlottedPoints)
    fig.caption += " Only " + std::to_string(kMaxPlottedPoints) + " of " + std::to_string(order.size()) +
                   " scene points are drawn; all are in the CSV files.";
  return fig;
}

}  // namespace shaker::report
