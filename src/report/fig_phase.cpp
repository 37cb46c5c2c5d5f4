#include "report/fig_phase.h"

#include "report/point_title.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "results/format.h"
#include "results/point_values.h"

namespace shaker::report {

namespace {

using nlohmann::json;

struct Profile {
  std::vector<double> phase;
  std::vector<Combined> bins;
  int seeds = 0;
  double cycles = 0;
};

double at(const json& a, std::size_t i) {
  return a.is_array() && i < a.size() && a[i].is_number() ? a[i].get<double>() : kNaN;
}

/// Combines the profile `values` (with per-bin intervals `intervals`, may be absent) of `block` over
/// the seeds, each divided by the seed's `scale_key` (1 when empty). Seeds whose bins differ from the
/// first seed's are left out.
Profile profile(const ResultSet& rs, int c, int p, const std::string& block, const std::string& values,
                const std::string& intervals, const std::string& scale_key) {
  Profile out;
  std::vector<std::vector<SeedSample>> per_bin;
  for (int i : rs.runs_at(c, p)) {
    const json* b = block_of(rs.runs[static_cast<std::size_t>(i)].result, block);
    if (!b || !b->contains("phase_deg") || !(*b)["phase_deg"].is_array() || !b->contains(values)) continue;
    const json& ph = (*b)["phase_deg"];
    if (out.phase.empty()) {
      for (std::size_t k = 0; k < ph.size(); ++k) out.phase.push_back(at(ph, k));
      per_bin.resize(ph.size());
    } else if (ph.size() != out.phase.size()) {
      continue;
    }
    double scale = 1;
    if (!scale_key.empty()) {
      scale = b->contains(scale_key) && (*b)[scale_key].is_number() ? (*b)[scale_key].get<double>() : kNaN;
      if (!(scale > 0)) continue;
    }
    const double cycles = b->contains("cycles") && (*b)["cycles"].is_number() ? (*b)["cycles"].get<double>() : 0;
    const json& v = (*b)[values];
    const json none;
    const json& ci = !intervals.empty() && b->contains(intervals) ? (*b)[intervals] : none;
    for (std::size_t k = 0; k < per_bin.size(); ++k) {
      SeedSample s;
      s.value = at(v, k) / scale;
      s.cycles = cycles;
      if (ci.is_array() && k < ci.size() && ci[k].is_array()) {
        s.lo = at(ci[k], 0) / scale;
        s.hi = at(ci[k], 1) / scale;
      }
      if (!std::isfinite(s.value)) s.value = kNaN;
      per_bin[k].push_back(s);
    }
    ++out.seeds;
    out.cycles += cycles;
  }
  for (const auto& b : per_bin) out.bins.push_back(combine_seeds(b));
  return out;
}

std::string band_data(const Profile& pr) {
  std::ostringstream d;
  for (std::size_t k = 0; k < pr.bins.size(); ++k) {
    const Combined& b = pr.bins[k];
    if (!b.defined() || !std::isfinite(pr.phase[k])) continue;
    d << pr.phase[k] << ' ' << b.value << ' ' << (b.has_interval() ? b.lo : b.value) << ' '
      << (b.has_interval() ? b.hi : b.value) << '\n';
  }
  return d.str();
}

/// A y range around the profiles' means: with few seeds the per-bin bands (t_{k-1} spread) can be
/// many times the signal and would flatten the curves; bands beyond the range are clipped.
std::string mean_range(const std::vector<std::pair<int, Profile>>& profiles) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& [c, pr] : profiles)
    for (const auto& b : pr.bins)
      if (b.defined()) lo = std::min(lo, b.value), hi = std::max(hi, b.value);
  if (!std::isfinite(lo)) return "";
  double span = hi - lo;
  if (!(span > 0)) span = std::max(std::abs(hi), 1e-12);
  std::ostringstream s;
  s << "set yrange [" << lo - 0.35 * span << ":" << hi + 0.35 * span << "]\n";
  return s.str();
}

/// gnuplot plot clauses for the overlaid profiles: a translucent band and a line per configuration.
std::string overlay(const std::vector<std::pair<int, Profile>>& profiles, const ResultSet& rs, const std::string& prefix,
                    std::vector<std::pair<std::string, std::string>>& data) {
  std::ostringstream plot;
  bool first = true;
  for (const auto& [c, pr] : profiles) {
    std::string d = band_data(pr);
    if (d.empty()) continue;
    const std::string file = prefix + std::to_string(c) + ".dat";
    data.emplace_back(file, d);
    const std::string colour = config_colour(c);
    plot << (first ? "" : ", ") << "'" << file << "' using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '"
         << colour << "' notitle, '" << file << "' using 1:2 with lines lw 1.6 lc rgb '" << colour << "' title "
         << gp_quote(rs.configs[static_cast<std::size_t>(c)].label + " (" + fmt_coverage(pr.seeds, pr.cycles) + ")");
    first = false;
  }
  return plot.str();
}

/// The fixed phase windows of one configuration at a point: per 5-degree bin the event window
/// (0 flight, 1 impact, 2 rest) that holds most of its steps, summed over the seeds' wall_shear.csv
/// (docs/observables.md, wall_shear). The reference configuration's when it ran the point, so every
/// configuration's profile is drawn against the same windows.
struct PhaseWindows {
  std::vector<double> phase;  ///< bin centres (deg)
  std::vector<int> window;
  int config = -1;
};

PhaseWindows common_windows(const ResultSet& rs, int p) {
  std::vector<int> order;
  if (rs.reference >= 0) order.push_back(rs.reference);
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c)
    if (c != rs.reference) order.push_back(c);
  for (int c : order) {
    if (!rs.has(c, p)) continue;
    std::vector<double> phase;
    std::vector<std::array<double, 3>> sum;
    for (int i : rs.runs_at(c, p)) {
      std::ifstream in(rs.runs[static_cast<std::size_t>(i)].dir() / "wall_shear.csv");
      std::string line;
      if (!std::getline(in, line)) continue;
      std::vector<std::string> head;
      std::stringstream hs(line);
      for (std::string f; std::getline(hs, f, ',');) head.push_back(f);
      auto col = [&](const std::string& n) { return static_cast<int>(std::find(head.begin(), head.end(), n) - head.begin()); };
      const int cp = col("phase_deg"), cw[3] = {col("flight_fraction"), col("impact_fraction"), col("rest_fraction")};
      if (cp >= static_cast<int>(head.size()) || cw[0] >= static_cast<int>(head.size()) ||
          cw[1] >= static_cast<int>(head.size()) || cw[2] >= static_cast<int>(head.size()))
        continue;
      std::vector<double> ph;
      std::vector<std::array<double, 3>> fr;
      while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ls(line);
        for (std::string f; std::getline(ls, f, ',');) v.push_back(std::strtod(f.c_str(), nullptr));
        if (v.size() < head.size()) break;
        ph.push_back(v[static_cast<std::size_t>(cp)]);
        fr.push_back({v[static_cast<std::size_t>(cw[0])], v[static_cast<std::size_t>(cw[1])], v[static_cast<std::size_t>(cw[2])]});
      }
      if (phase.empty()) phase = ph, sum.assign(ph.size(), {0, 0, 0});
      if (ph.size() != phase.size()) continue;
      for (std::size_t k = 0; k < ph.size(); ++k)
        for (int w = 0; w < 3; ++w) sum[k][static_cast<std::size_t>(w)] += fr[k][static_cast<std::size_t>(w)];
    }
    if (phase.size() < 2) continue;
    PhaseWindows out;
    out.phase = phase, out.config = c;
    for (const auto& f : sum) {
      const double most = std::max({f[0], f[1], f[2]});
      out.window.push_back(!(most > 0) ? -1 : f[1] == most ? 1 : f[0] == most ? 0 : 2);
    }
    return out;
  }
  return {};
}

/// gnuplot rectangles behind the curves for the flight (blue) and impact (orange) bins of `w`.
std::string window_shading(const PhaseWindows& w) {
  std::ostringstream s;
  if (w.phase.size() < 2) return "";
  const double half = 0.5 * (w.phase[1] - w.phase[0]);
  int id = 1;
  for (std::size_t k = 0; k < w.window.size();) {
    const int win = w.window[k];
    std::size_t e = k;
    while (e + 1 < w.window.size() && w.window[e + 1] == win) ++e;
    if (win == 0 || win == 1)
      s << "set object " << id++ << " rect from " << w.phase[k] - half << ", graph 0 to " << w.phase[e] + half
        << ", graph 1 behind fc rgb '" << (win == 0 ? "#c6dbef" : "#fdd0a2") << "' fs solid 0.55 noborder\n";
    k = e + 1;
  }
  return s.str();
}

}  // namespace

Figure phase_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  Figure fig;
  fig.id = "fig4";
  fig.title = "Fig. 4: side-wall tangential force, contacts and collision onsets against the phase";
  const int nc = static_cast<int>(rs.configs.size()), np = static_cast<int>(rs.points.size());
  Csv shear({"point", "configuration", "phase_deg", "tangential_N", "lo_N", "hi_N", "tangential_over_Mg", "lo_over_Mg",
             "hi_over_Mg", "seeds", "cycles"});
  Csv contacts({"point", "configuration", "phase_deg", "contacts_mean", "contacts_lo", "contacts_hi", "onsets_per_cycle",
                "onsets_lo", "onsets_hi", "seeds", "cycles"});
  std::vector<std::pair<int, int>> order;  // (-configurations with wall_shear, point)
  std::map<std::pair<int, int>, std::array<Profile, 4>> prof;  // F_t [N], F_t/Mg, contacts, onsets
  for (int p = 0; p < np; ++p) {
    int k = 0;
    for (int c = 0; c < nc; ++c) {
      if (!rs.has(c, p)) continue;
      std::array<Profile, 4> a = {profile(rs, c, p, "wall_shear", "tangential_N", "tangential_ci95_N", ""),
                                  profile(rs, c, p, "wall_shear", "tangential_N", "tangential_ci95_N", "bed_weight_N"),
                                  profile(rs, c, p, "wall_contacts", "contacts_mean", "", ""),
                                  profile(rs, c, p, "wall_contacts", "per_cycle", "per_cycle_ci95", "")};
      const std::string& pn = rs.points[static_cast<std::size_t>(p)].name;
      const std::string& cl = rs.configs[static_cast<std::size_t>(c)].label;
      for (std::size_t b = 0; b < a[0].bins.size(); ++b) {
        const Combined& n = a[0].bins[b];
        const Combined m = b < a[1].bins.size() ? a[1].bins[b] : Combined{};
        shear.row({pn, cl, csv_num(a[0].phase[b]), csv_num(n.value), csv_num(n.lo), csv_num(n.hi), csv_num(m.value),
                   csv_num(m.lo), csv_num(m.hi), std::to_string(n.seeds), csv_num(n.cycles)});
      }
      const Profile& on = a[3];
      for (std::size_t b = 0; b < std::max(a[2].bins.size(), on.bins.size()); ++b) {
        const Combined cm = b < a[2].bins.size() ? a[2].bins[b] : Combined{};
        const Combined o = b < on.bins.size() ? on.bins[b] : Combined{};
        const double ph = b < a[2].phase.size() ? a[2].phase[b] : on.phase[b];
        contacts.row({pn, cl, csv_num(ph), csv_num(cm.value), csv_num(cm.lo), csv_num(cm.hi), csv_num(o.value), csv_num(o.lo),
                      csv_num(o.hi), std::to_string(std::max(cm.seeds, o.seeds)), csv_num(std::max(cm.cycles, o.cycles))});
      }
      if (!a[0].bins.empty()) ++k;
      if (!a[0].bins.empty() || !a[2].bins.empty()) prof[{c, p}] = std::move(a);
    }
    if (k) order.emplace_back(-k, p);
  }
  files.push_back({"fig4_wall_shear.csv", shear.str()});
  files.push_back({"fig4_contacts.csv", contacts.str()});
  fig.csv_files = {"fig4_wall_shear.csv", "fig4_contacts.csv"};
  if (prof.empty()) {
    fig.empty_reason = "no runs for this figure (no wall_shear or wall_contacts in the inputs)";
    return fig;
  }
  std::sort(order.begin(), order.end());
  int shown = 0;
  for (const auto& [negk, p] : order) {
    if (shown++ == kMaxPlottedPoints) break;
    const std::string pn = point_title(rs.points[static_cast<std::size_t>(p)]);
    std::vector<std::pair<int, Profile>> force, cont, ons;
    for (int c = 0; c < nc; ++c) {
      auto it = prof.find({c, p});
      if (it == prof.end()) continue;
      force.emplace_back(c, it->second[1]);
      cont.emplace_back(c, it->second[2]);
      ons.emplace_back(c, it->second[3]);
    }
    const PhaseWindows windows = common_windows(rs, p);
    const std::string shading = window_shading(windows);
    {
      Panel panel;
      panel.title = pn + ": side-wall tangential force";
      const std::string plot_title = panel.title;
      if (!shading.empty())
        panel.title += "; shaded: flight (blue) and impact (orange), the fixed phase windows of " +
                       rs.configs[static_cast<std::size_t>(windows.config)].label;
      std::vector<std::pair<std::string, std::string>> data;
      std::string plot = overlay(force, rs, "t", data);
      if (plot.empty()) {
        panel.skipped = "no tangential-force profile";
      } else {
        std::ostringstream s;
        s << "set title " << gp_quote(plot_title) << "\nset xlabel 'phase φ [deg] (container y = a sin φ)'\n"
          << "set ylabel 'F_t / (M g)  (positive: upward on the bed)'\nset xrange [0:360]\nset xtics 45\n"
          << "set key below\nset xzeroaxis lt -1\n" << shading << mean_range(force) << "plot " << plot << "\n";
        std::string err;
        auto svg = gp.render(s.str(), data, 640, 440, &err);
        if (svg) panel.svg = inline_svg(*svg, "f4t" + std::to_string(p) + "_");
        else panel.skipped = err;
      }
      fig.panels.push_back(panel);
    }
    {
      Panel panel;
      panel.title = pn + ": side-wall contacts and collision onsets";
      std::vector<std::pair<std::string, std::string>> data;
      std::string p1 = overlay(cont, rs, "c", data), p2 = overlay(ons, rs, "o", data);
      if (p1.empty() && p2.empty()) {
        panel.skipped = "no wall_contacts profile";
      } else {
        std::ostringstream s;
        s << "set multiplot layout 2,1 title " << gp_quote(panel.title) << "\nset xrange [0:360]\nset xtics 45\n"
          << "set lmargin 10\nunset key\n";
        if (!p1.empty()) s << "set ylabel 'active wall contacts'\nset format x ''\n" << mean_range(cont) << "plot " << p1 << "\n";
        s << "set format x '%g'\nset xlabel 'phase φ [deg]'\n";
        // One legend, under the lower panel (the colours are the same in both).
        if (!p2.empty()) s << "set ylabel 'onsets per cycle per bin'\nset key below\n" << mean_range(ons) << "plot " << p2 << "\n";
        s << "unset multiplot\n";
        std::string err;
        auto svg = gp.render(s.str(), data, 640, 620, &err);
        if (svg) panel.svg = inline_svg(*svg, "f4c" + std::to_string(p) + "_");
        else panel.skipped = err;
      }
      fig.panels.push_back(panel);
    }
  }
  fig.caption = "Per-bin means over all measured cycles, combined over seeds bin by bin; bands: per-bin 95 % intervals "
                "(wall_shear.tangential_ci95_N, wall_contacts.per_cycle_ci95; contacts have no per-run interval, so a band "
                "appears only from the seed spread). The y range follows the means; wider bands are clipped.";
  if (static_cast<int>(order.size()) > kMaxPlottedPoints)
    fig.caption += " Only " + std::to_string(kMaxPlottedPoints) + " of " + std::to_string(order.size()) +
                   " scene points are drawn; all are in the CSV files.";
  return fig;
}

}  // namespace shaker::report
