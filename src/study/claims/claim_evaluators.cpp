#include "study/claims/claim_evaluators.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <regex>

#include "results/format.h"
#include "study/claims/claim_rules.h"

namespace shaker::report {

Resolution parse_resolution(const std::string& text, double default_value, bool default_relative) {
  static const std::regex num(R"(([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][-+]?[0-9]+)?\s*(%)?)");
  std::smatch m;
  Resolution r{default_value, default_relative, false};
  if (std::regex_search(text, m, num)) {
    r.value = std::stod(m[1].str() + m[3].str());
    r.relative = m[4].matched;
    if (r.relative) r.value /= 100;
    r.from_text = true;
  }
  return r;
}

bool parse_band(const std::string& rule, double& centre, double& half) {
  static const std::regex band(R"(within\s+([-+]?[0-9]*\.?[0-9]+)\s*(±|\+-|\+/-)\s*([0-9]*\.?[0-9]+))");
  std::smatch m;
  if (!std::regex_search(rule, m, band)) return false;
  centre = std::stod(m[1].str());
  half = std::stod(m[3].str());
  return true;
}

ClaimResult aggregate(const std::vector<ClaimItem>& items, const std::string& what) {
  ClaimResult r;
  int n = 0, rep = 0, no = 0, inc = 0;
  for (const auto& i : items) {
    if (i.verdict == V::NoData || i.verdict == V::NoEvaluator) continue;
    ++n;
    rep += i.verdict == V::Reproduced;
    no += i.verdict == V::NotReproduced;
    inc += i.verdict == V::Inconclusive;
  }
  if (n == 0) {
    r.verdict = V::NoData;
    r.detail = "no " + what;
    return r;
  }
  r.verdict = rep == n ? V::Reproduced : no == n ? V::NotReproduced : V::Inconclusive;
  auto describe = [](const ClaimItem& i, bool with_verdict) {
    return i.point + (i.point.empty() ? "" : " ") + i.item + " = " + fmt_interval(i.value) + " (" +
           fmt_coverage(i.value.seeds, i.value.cycles) + (with_verdict ? std::string("; ") + verdict_text(i.verdict) : "") +
           (i.note.empty() ? "" : "; " + i.note) + ")";
  };
  if (n > 1) {
    r.detail = std::to_string(rep) + " reproduced, " + std::to_string(no) + " not reproduced, " + std::to_string(inc) +
               " inconclusive of " + std::to_string(n) + " " + what;
  }
  // A few elementary tests are listed in full; more are in claims.csv.
  if (n <= 4) {
    std::string list;
    for (const auto& i : items)
      if (i.verdict != V::NoData && i.verdict != V::NoEvaluator) list += (list.empty() ? "" : "; ") + describe(i, n > 1);
    r.detail += (r.detail.empty() ? "" : ": ") + list;
  }
  return r;
}

const std::map<std::string, ClaimEvaluator>& claim_evaluators() {
  static const std::map<std::string, ClaimEvaluator> table = {
      {"drag_down", drag_down},
      {"impulse_asymmetry", impulse_asymmetry},
      {"onsets_rising", onsets_rising},
      {"j_zero_frictionless_wall", j_zero_frictionless_wall},
      {"j_falls_with_mu_pw", j_falls_with_mu_pw},
      {"w_constant_small_alpha", w_constant_small_alpha},
      {"w_linear_large_alpha", w_linear_large_alpha},
      {"h_fraction", h_fraction},
      {"h_falls_with_amplitude", h_falls_with_amplitude},
      {"j_rises_with_amplitude", j_rises_with_amplitude},
      {"w_h_insensitive_to_mu", w_h_insensitive_to_mu},
      {"w_rises_with_restitution", w_rises_with_restitution},
  };
  return table;
}

ClaimResult all_of(const std::vector<ClaimItem>& items, const std::string& what) {
  ClaimResult r = aggregate(items, what);
  bool any_not = false;
  for (const auto& i : items) any_not = any_not || i.verdict == V::NotReproduced;
  if (any_not) r.verdict = V::NotReproduced;
  return r;
}

}  // namespace shaker::report
