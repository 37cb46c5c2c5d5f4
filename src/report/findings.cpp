#include "report/findings.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "report/answer_table.h"
#include "results/format.h"
#include "results/point_values.h"
#include "study/claims/claim_rules.h"

namespace shaker::report {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? (i + 1 == v.size() ? " and " : ", ") : "") + v[i];
  return s;
}

// "0.089–0.11": the range of a few values.
std::string span(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return "";
  return v.front() == v.back() || fmt(v.front()) == fmt(v.back()) ? fmt(v.front()) : fmt(v.front()) + " to " + fmt(v.back());
}

}  // namespace

std::vector<std::string> findings(const ResultSet& rs, const ClaimVerdicts& claims, const std::vector<Figure>& figures) {
  std::vector<std::string> out;
  // The Table 1 scene of each configuration: its point with the most runs. A configuration whose
  // label adds a setting to another's ("native/paper_linear (clamp_normal=true)") is a variant of
  // it: named only where it does not go with its base.
  std::map<std::string, std::string> group_of;  // configuration label -> its flow group
  std::vector<std::pair<std::string, std::string>> rows;  // label, group, in configuration order
  std::vector<std::string> drag_down_still, drag_other_flow;
  std::vector<double> flux_down, drag_flow;
  bool any_drag_down_flow = false;
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c) {
    int best = -1;
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      const SceneFacts& f = rs.points[static_cast<std::size_t>(p)].facts;
      if (!rs.has(c, p) || !answer_point(f) || !table1_scene(f)) continue;
      if (best < 0 || rs.runs_at(c, p).size() > rs.runs_at(c, best).size()) best = p;
    }
    if (best < 0) continue;
    const std::string& label = rs.configs[static_cast<std::size_t>(c)].label;
    const std::string l = combined_direction(rs, c, best, Wall::Left), r = combined_direction(rs, c, best, Wall::Right);
    const Combined flux = mean_of({combined(rs, c, best, wall_quantity(Wall::Left, "band_flux_down_per_cycle")),
                                   combined(rs, c, best, wall_quantity(Wall::Right, "band_flux_down_per_cycle"))});
    const Combined drag = combined_over_weight(rs, c, best, block_quantity("wall_shear", "net_tangential_N"));
    const bool flows_down = l == "down" && r == "down";
    const std::string group = flows_down ? "down" : l == "none" && r == "none" ? "none" : "left " + l + ", right " + r;
    group_of[label] = group;
    rows.emplace_back(label, group);
    if (flows_down && flux.defined()) flux_down.push_back(flux.value);
    if (drag.below_zero() && flows_down) any_drag_down_flow = true, drag_flow.push_back(drag.value);
    else if (drag.below_zero()) drag_down_still.push_back(label + " (" + fmt(drag.value) + " M g)");
    else if (flows_down) drag_other_flow.push_back(label + " (" + fmt_interval(drag) + " M g)");
  }
  std::vector<std::string> down, none, mixed;
  int variants_along = 0;
  for (const auto& [label, group] : rows) {
    const auto paren = label.find(" (");
    if (paren != std::string::npos) {
      auto base = group_of.find(label.substr(0, paren));
      if (base != group_of.end() && base->second == group) {
        ++variants_along;
        continue;
      }
    }
    (group == "down" ? down : group == "none" ? none : mixed).push_back(group == "down" || group == "none" ? label : label + " (" + group + ")");
  }
  if (!rows.empty()) {
    std::vector<std::string> parts;
    if (!down.empty())
      parts.push_back("the bed goes down at both side walls under " + join(down) +
                      (flux_down.empty() ? "" : " (" + span(flux_down) + " particles per cycle cross the wall band)"));
    if (!none.empty()) parts.push_back("no wall flow is resolved under " + join(none));
    if (!mixed.empty()) parts.push_back("the walls disagree under " + join(mixed));
    std::string s = "At the paper's Table 1 scene (W/d 50, H/d 20, a/d 1, 20 Hz) ";
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? "; " : "") + parts[i];
    if (variants_along)
      s += "; the " + std::to_string(variants_along) + " settings variants of these models (the configurations with a setting in brackets) go with their model";
    out.push_back(s + ".");
  }
  if (any_drag_down_flow || !drag_down_still.empty() || !drag_other_flow.empty()) {
    std::vector<std::string> parts;
    if (any_drag_down_flow)
      parts.push_back(std::string("at that scene the net side-wall drag is downward under ") +
                      (drag_other_flow.empty() ? "every configuration" : std::to_string(drag_flow.size()) + " of the " +
                                                                             std::to_string(drag_flow.size() + drag_other_flow.size()) +
                                                                             " configurations") +
                      " whose walls carry the bed down (" + span(drag_flow) + " bed weights), as the paper's mechanism has it");
    if (!drag_other_flow.empty()) parts.push_back("the walls flow down without a resolved downward drag under " + join(drag_other_flow));
    if (!drag_down_still.empty())
      parts.push_back("a downward drag comes without wall flow under " + join(drag_down_still) +
                      ", so a drag alone does not make the rolls");
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? "; " : "") + parts[i];
    s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    out.push_back(s + ".");
  }
  // Claims: the paper's model's tally, and how many verdicts another model changes.
  if (claims.file.found && !claims.file.rows.empty() && rs.reference >= 0) {
    int yes = 0, no = 0, open = 0, changed = 0;
    for (const auto& row : claims.by_claim) {
      const Verdict ref = row[static_cast<std::size_t>(rs.reference)].verdict;
      yes += ref == Verdict::Reproduced, no += ref == Verdict::NotReproduced, open += ref == Verdict::Inconclusive;
      bool differs = false;
      for (std::size_t c = 0; c < row.size(); ++c) {
        const Verdict v = row[c].verdict;
        if (static_cast<int>(c) != rs.reference && (v == Verdict::Reproduced || v == Verdict::NotReproduced) &&
            (ref == Verdict::Reproduced || ref == Verdict::NotReproduced) && v != ref)
          differs = true;
      }
      changed += differs;
    }
    out.push_back("Of the paper's " + std::to_string(claims.file.rows.size()) + " claims, its own model (" +
                  rs.configs[static_cast<std::size_t>(rs.reference)].label + ") reproduces " + std::to_string(yes) +
                  ", does not reproduce " + std::to_string(no) + " and leaves " + std::to_string(open) +
                  " inconclusive; " +
                  (changed == 0 ? std::string("no other configuration turns a decided verdict the other way.")
                                : "the other configurations turn " + std::to_string(changed) +
                                      (changed == 1 ? " decided verdict" : " decided verdicts") + " the other way."));
  }
  for (const Figure& f : figures)
    for (const auto& s : f.findings) out.push_back(s);
  return out;
}

}  // namespace shaker::report
