// Reading docs/claims.md and the small pieces of the verdict logic: the claims table parser (pipes
// inside cells), resolutions, bands, Spearman's ρ and the seed-combination rule.

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "study/claims/claim_evaluators.h"
#include "study/claims/claims.h"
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

TEST(ReportClaims, SpearmanRanksWithTies) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {10, 20, 30, 100}), 1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3}, {3, 2, 1}), -1.0);
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {1, 1, 2, 2}), 0.894427, 1e-6);
  EXPECT_TRUE(std::isnan(spearman({1, 2, 3}, {5, 5, 5})));
}

TEST(ReportSeeds, CombinationTakesTheLargerOfWithinAndBetweenSeedSpread) {
  // One seed: its own interval.
  Combined one = combine_seeds({{2.0, 1.5, 2.7, 100}});
  EXPECT_DOUBLE_EQ(one.lo, 1.5);
  EXPECT_DOUBLE_EQ(one.hi, 2.7);
  // Three seeds agreeing closely: the per-seed intervals dominate, sqrt(3 * 0.3^2) / 3.
  Combined close = combine_seeds({{1.00, 0.7, 1.3, 100}, {1.01, 0.71, 1.31, 100}, {0.99, 0.69, 1.29, 100}});
  EXPECT_NEAR(close.value, 1.0, 1e-12);
  EXPECT_NEAR(close.half(), 0.3 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(close.seeds, 3);
  EXPECT_DOUBLE_EQ(close.cycles, 300);
  // Three seeds that disagree: the spread dominates, t(2) s / sqrt(3).
  Combined spread = combine_seeds({{1, 0.99, 1.01, 100}, {2, 1.99, 2.01, 100}, {3, 2.99, 3.01, 100}});
  EXPECT_NEAR(spread.half(), 4.303 * 1.0 / std::sqrt(3.0), 1e-3);
  // Undefined seeds are left out; a seed without interval leaves only the spread.
  Combined partial = combine_seeds({{kNaN, kNaN, kNaN, 100}, {1, kNaN, kNaN, 100}, {1, kNaN, kNaN, 100}});
  EXPECT_EQ(partial.seeds, 2);
  EXPECT_DOUBLE_EQ(partial.half(), 0);
  EXPECT_FALSE(combine_seeds({}).defined());
  // A difference of independent readings: sqrt(h_a^2 + h_b^2).
  Combined d = difference(one, close);
  EXPECT_NEAR(d.half(), std::hypot(one.half(), close.half()), 1e-12);
}

}  // namespace
}  // namespace shaker::report
