// Reading docs/claims.md and the small pieces of the verdict logic: the claims table parser (pipes
// inside cells), resolutions, bands, the interval rules, the weighted slope and the seed-combination rule.

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "study/claims/claim_evaluators.h"
#include "study/claims/claims.h"
#include "study/claims/claim_rules.h"
#include "results/combined.h"
#include "support/test_support.h"

namespace shaker::report {
namespace {

TEST(ReportClaims, ProjectClaimsFileParsesWithPipesInsideCells) {
  ClaimsFile f = read_claims(test::source_dir() / "docs" / "claims.md");
  if (!f.found) GTEST_SKIP() << "docs/claims.md not written yet";
  ASSERT_FALSE(f.rows.empty()) << f.error;
  std::map<std::string, ClaimRow> by_id;
  for (const auto& r : f.rows) by_id[r.id] = r;
  for (const char* id : {"drag_down", "impulse_asymmetry", "onsets_rising", "j_zero_frictionless_wall",
                         "w_constant_small_alpha", "h_fraction"})
    EXPECT_TRUE(by_id.count(id)) << id;
  const auto& evaluators = claim_evaluators();
  for (const auto& r : f.rows) EXPECT_TRUE(evaluators.count(r.id)) << "no evaluator for " << r.id;
}

TEST(ReportClaims, TableParserKeepsAbsoluteValueBarsInTheirCell) {
  ClaimsFile f = parse_claims(
      "text\n\n| id | claim | rule | resolution |\n|---|---|---|---|\n"
      "| `a` | A | x \\| y and |w(2W) − w(W)|/w(W) < 0.2 | 50 % of |value| |\n|b|B|rule b|1.5 d|\nafter\n");
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_EQ(f.rows[0].id, "a");
  EXPECT_EQ(f.rows[0].rule, "x | y and |w(2W) − w(W)|/w(W) < 0.2");
  EXPECT_EQ(f.rows[0].resolution, "50 % of |value|");
  EXPECT_EQ(f.rows[1].id, "b");
  EXPECT_EQ(f.rows[1].resolution, "1.5 d");
  EXPECT_FALSE(parse_claims("no table here\n").error.empty());
}

TEST(ReportClaims, ResolutionsAndBandsAreReadFromTheText) {
  Resolution r = parse_resolution("interval half-width ≤ 50 % of |value|", 9, false);
  EXPECT_TRUE(r.relative);
  EXPECT_DOUBLE_EQ(r.value, 0.5);
  r = parse_resolution("w ± 1.5 d, h ± 1.5 d", 9, true);
  EXPECT_FALSE(r.relative);
  EXPECT_DOUBLE_EQ(r.value, 1.5);
  r = parse_resolution("h/H ± 0.05", 9, true);
  EXPECT_DOUBLE_EQ(r.value, 0.05);
  r = parse_resolution("", 0.2, true);
  EXPECT_FALSE(r.from_text);
  EXPECT_DOUBLE_EQ(r.value, 0.2);
  double c = 0, h = 0;
  ASSERT_TRUE(parse_band("`h_over_H` interval within 0.86 ± 0.05 → reproduced", c, h));
  EXPECT_DOUBLE_EQ(c, 0.86);
  EXPECT_DOUBLE_EQ(h, 0.05);
  EXPECT_FALSE(parse_band("no band", c, h));
}

TEST(ReportClaims, WeightedSlopeHasTheClosedFormOfItsPointUncertainties) {
  // Three points on y = 2 x + 1 with 95 % half-widths 1.96 (se = 1): slope 2, se = 1/sqrt(sum (x - mean)^2) = 1/sqrt(2).
  auto pt = [](double v, double h) {
    Combined c;
    c.value = v, c.lo = v - h, c.hi = v + h, c.seeds = 1, c.cycles = 200;
    return c;
  };
  std::string note;
  Combined s = weighted_slope({0, 1, 2}, {pt(1, 1.96), pt(3, 1.96), pt(5, 1.96)}, note);
  EXPECT_NEAR(s.value, 2, 1e-12);
  EXPECT_NEAR(s.hi - s.value, 1.96 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(s.seeds, 3);
  // A point four times as precise pulls the fit: weights 1, 16, 1 leave the slope of the outer pair.
  s = weighted_slope({0, 1, 2}, {pt(0, 1.96), pt(10, 0.49), pt(2, 1.96)}, note);
  EXPECT_NEAR(s.value, 1, 1e-12);
  // Intervals wider than the differences give an interval that contains 0: no trend is claimed.
  s = weighted_slope({0.6, 0.8, 1.0}, {pt(0.70, 0.2), pt(0.66, 0.2), pt(0.64, 0.2)}, note);
  std::string rn;
  EXPECT_EQ(side_rule(s, 0, -1, rn), Verdict::Inconclusive) << rn;
  // Too few points with an interval: undefined.
  s = weighted_slope({0, 1}, {pt(1, 1), Combined{}}, note);
  EXPECT_FALSE(s.defined());
}

TEST(ReportClaims, IntervalRulesDecideWheneverTheIntervalClearsTheBand) {
  auto iv = [](double lo, double hi) {
    Combined c;
    c.value = 0.5 * (lo + hi), c.lo = lo, c.hi = hi;
    return c;
  };
  std::string note;
  // Wholly outside the band, however wide: not reproduced.
  EXPECT_EQ(band_rule(iv(0.62, 0.77), 0.86, 0.05, note), Verdict::NotReproduced);
  EXPECT_EQ(band_rule(iv(0.83, 0.89), 0.86, 0.05, note), Verdict::Reproduced);
  EXPECT_EQ(band_rule(iv(0.75, 0.85), 0.86, 0.05, note), Verdict::Inconclusive);
  // A ratio wholly above 1 is reproduced whatever its width; one straddling 1 is not decided.
  EXPECT_EQ(side_rule(iv(2.0, 9.0), 1, +1, note), Verdict::Reproduced);
  EXPECT_EQ(side_rule(iv(0.2, 0.9), 1, +1, note), Verdict::NotReproduced);
  EXPECT_EQ(side_rule(iv(0.9, 1.2), 1, +1, note), Verdict::Inconclusive);
  EXPECT_EQ(side_rule(iv(-3, -1), 0, -1, note), Verdict::Reproduced);
}

TEST(ReportClaims, AConjunctionIsRefutedByAnyRefutedPart) {
  auto it = [](Verdict v) {
    ClaimItem i;
    i.verdict = v;
    return i;
  };
  EXPECT_EQ(all_of({it(Verdict::Reproduced), it(Verdict::NotReproduced)}, "tests").verdict, Verdict::NotReproduced);
  EXPECT_EQ(all_of({it(Verdict::Reproduced), it(Verdict::Inconclusive)}, "tests").verdict, Verdict::Inconclusive);
  EXPECT_EQ(all_of({it(Verdict::Reproduced), it(Verdict::Reproduced)}, "tests").verdict, Verdict::Reproduced);
  // The plain aggregate calls a mixture inconclusive.
  EXPECT_EQ(aggregate({it(Verdict::Reproduced), it(Verdict::NotReproduced)}, "tests").verdict, Verdict::Inconclusive);
}

TEST(ReportSeeds, DifferenceOfIndependentReadingsAddsTheirHalfWidthsInQuadrature) {
  const Combined a = combine_seeds({{2.0, 1.5, 2.7, 100}});
  const Combined b = combine_seeds({{1.00, 0.7, 1.3, 100}, {1.01, 0.71, 1.31, 100}});
  const Combined d = difference(a, b);
  EXPECT_NEAR(d.value, a.value - b.value, 1e-12);
  EXPECT_NEAR(d.half(), std::hypot(a.half(), b.half()), 1e-12);
}

}  // namespace
}  // namespace shaker::report
