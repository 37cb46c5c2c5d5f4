// `shaker report` end to end on synthetic result.json files: the contact-model table's differences
// and flags, the seed rule, claim verdicts, null handling, skipped runs, sweep-only figures and a
// self-contained HTML page.

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "report/fake_runs.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;
namespace fx = test::report_fixture;
using test::read_text;
using Row = std::map<std::string, std::string>;

/// CSV rows as column -> cell (the report's CSVs quote only cells with commas or quotes).
std::vector<Row> read_csv(const std::filesystem::path& f) {
  std::vector<Row> rows;
  std::ifstream in(f);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cur;
    bool quoted = false;
    for (std::size_t i = 0; i < l.size(); ++i) {
      char c = l[i];
      if (quoted) {
        if (c == '"' && i + 1 < l.size() && l[i + 1] == '"') cur += '"', ++i;
        else if (c == '"') quoted = false;
        else cur += c;
      } else if (c == '"') quoted = true;
      else if (c == ',') cells.push_back(cur), cur.clear();
      else cur += c;
    }
    cells.push_back(cur);
    return cells;
  };
  if (!std::getline(in, line)) return rows;
  auto head = split(line);
  while (std::getline(in, line)) {
    auto cells = split(line);
    Row r;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) r[head[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

Row find_row(const std::vector<Row>& rows, const Row& match) {
  for (const auto& r : rows) {
    bool ok = true;
    for (const auto& [k, v] : match) ok = ok && r.count(k) && r.at(k) == v;
    if (ok) return r;
  }
  return {};
}

std::string fx_num(double x) {
  std::string t = std::to_string(x);
  t.erase(t.find_last_not_of('0') + 1);
  if (t.back() == '.') t.pop_back();
  return t;
}

test::CommandResult report(const test::TempDir& dir, const std::string& inputs = "runs") {
  return test::run_shaker("report '" + (dir / inputs).string() + "' --out '" + (dir / "report").string() + "'");
}

/// A claims file with the given rows (id, rule, resolution).
void write_claims(const std::filesystem::path& f, const std::vector<std::array<std::string, 3>>& rows) {
  std::ofstream out(f);
  out << "# Claims\n\n| id | claim | rule | resolution |\n|---|---|---|---|\n";
  for (const auto& r : rows) out << "| " << r[0] << " | claim " << r[0] << " | " << r[1] << " | " << r[2] << " |\n";
}

bool gnuplot_present() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

TEST(Report, ContactModelTableShowsDifferenceFromPaperModel) {
  test::TempDir dir;
  fx::FakeRun paper;
  paper.write(dir / "runs" / "paper");
  fx::FakeRun smooth;
  smooth.model = "frictionless";
  smooth.net = 0;
  smooth.net_half = 1e-5;  // net drag +3e-4 N above the paper model's, far outside the combined 5.1e-5
  smooth.write(dir / "runs" / "smooth");
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  auto rows = test::read_json(dir / "runs" / "paper" / "result.json");  // inputs untouched
  EXPECT_EQ(rows["status"], "ok");
  auto csv = read_csv(dir / "report" / "contact_models.csv");
  Row net = find_row(csv, {{"configuration", "native/frictionless"}, {"quantity", "net_tangential_N"}});
  ASSERT_FALSE(net.empty());
  EXPECT_EQ(net["reference"], "native/paper_linear");
  EXPECT_NEAR(std::stod(net["diff"]), 3e-4, 1e-12);
  const double half = std::hypot(5e-5, 1e-5);
  EXPECT_NEAR(std::stod(net["diff_hi"]) - std::stod(net["diff"]), half, 1e-12);
  EXPECT_EQ(net["significant"], "yes");
  EXPECT_EQ(net["seeds"], "1");
  EXPECT_EQ(net["cycles"], "200");
  // Equal onsets: a zero difference, not significant.
  Row onsets = find_row(csv, {{"configuration", "native/frictionless"}, {"quantity", "onsets_rising_per_cycle"}});
  EXPECT_EQ(onsets["significant"], "no");
  Row dir_row = find_row(csv, {{"configuration", "native/frictionless"}, {"quantity", "direction_left"}});
  EXPECT_EQ(dir_row["value"], "down");
  EXPECT_EQ(dir_row["diff"], "same");
  // The reference row has no difference.
  Row ref = find_row(csv, {{"configuration", "native/paper_linear"}, {"quantity", "net_tangential_N"}});
  EXPECT_EQ(ref["diff"], "");

  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("native/paper_linear (paper model, reference)"), std::string::npos);
  EXPECT_NE(md.find("Δ +0.0003 ± 5.1e-05 ✱"), std::string::npos) << md;
  EXPECT_NE(md.find("-0.0003 [-0.00035, -0.00025]; 1 seed, 200 cycles"), std::string::npos);
  EXPECT_NE(md.find("claims not defined"), std::string::npos);
}

TEST(Report, SeedsOfAPointAreCombinedAsReplicates) {
  test::TempDir dir;
  for (int seed : {1, 2}) {
    fx::FakeRun run;
    run.seed = seed;
    run.J = seed == 1 ? 1.0 : 1.2;
    run.J_half = 0.1;
    run.write(dir / "runs" / ("s" + std::to_string(seed)));
  }
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto csv = read_csv(dir / "report" / "contact_models.csv");
  Row j = find_row(csv, {{"configuration", "native/paper_linear"}, {"quantity", "J_left"}});
  ASSERT_FALSE(j.empty());
  EXPECT_NEAR(std::stod(j["value"]), 1.1, 1e-12);
  // Two seeds 3.2 standard errors apart: the test finds an offset, and the random-effects
  // half-width is t(1) times their spread, 12.706 * 0.1.
  EXPECT_NEAR(std::stod(j["hi"]) - 1.1, 12.706 * 0.1, 1e-3);
  EXPECT_EQ(j["seeds"], "2");
  EXPECT_EQ(j["cycles"], "400");
  // Both seeds of the one scene point, one configuration.
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("| P1 | W/d 15, H/d 20, a/d "), std::string::npos) << md;
  EXPECT_NE(md.find(" | 15 | 20 |"), std::string::npos) << md;
  EXPECT_NE(md.find("2 (seeds 1 2)"), std::string::npos);
}

TEST(Report, TwoShortSeedsThatBothReadDownAreAFlowDownNotNoFlow) {
  // A 200-cycle run of one scene and a two-seed sweep of 40 cycles at the Table 1 scene, both
  // seeds reading down: pooled, the walls go down (the rule before pooling gave t(1) = 12.7 times
  // their spread and the findings said "no wall flow").
  test::TempDir dir;
  fx::FakeRun single;
  single.band = -0.09, single.band_half = 0.02;
  single.write(dir / "runs" / "single");
  for (int seed : {1, 2}) {
    fx::FakeRun run;
    run.spec = fx::table1_spec();
    run.spec["run"]["measure_cycles"] = 40;
    run.cycles = 40;
    run.seed = seed;
    run.band = seed == 1 ? -0.07 : -0.09;
    run.band_half = 0.05;
    run.write(dir / "runs" / ("s" + std::to_string(seed)));
  }
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("the bed goes down at both side walls under native/paper_linear"), std::string::npos) << md.substr(0, 2000);
  EXPECT_EQ(md.find("no wall flow"), std::string::npos) << md.substr(0, 2000);
}

TEST(Report, RunsShorterThanTwoHundredCyclesGiveNumbersButNoVerdict) {
  // The quick tier (a few cycles) must not produce verdicts: the drag of this run is clearly
  // downward, yet with 4 measured cycles the claim is inconclusive and says why.
  test::TempDir dir;
  fx::FakeRun quick;
  quick.spec = fx::table1_spec();
  quick.cycles = 4;
  quick.write(dir / "runs" / "quick");
  write_claims(dir / "claims.md", {{"drag_down", "`wall_shear.net_tangential_N` interval entirely < 0", "interval half-width ≤ 50 % of |value|"}});
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "claims.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_text(dir / "report" / "report.md");
  const auto line = md.substr(md.find("| drag_down |"), md.find('\n', md.find("| drag_down |")) - md.find("| drag_down |"));
  EXPECT_EQ(line.find("**reproduced**"), std::string::npos) << line;
  EXPECT_NE(line.find("**inconclusive**"), std::string::npos) << line;
  EXPECT_NE(line.find("fewer than 200 measured cycles"), std::string::npos) << line;
  auto items = read_csv(dir / "report" / "claims.csv");
  Row it = find_row(items, {{"claim", "drag_down"}});
  ASSERT_FALSE(it.empty());
  EXPECT_EQ(it["verdict"], "inconclusive");
}

TEST(Report, CountAndBedDepthSpellingsOfOneBedAreOneScenePoint) {
  // W/d = 15 with H/d = 20 is 300 particles, the count of the other run: the same scene, so the two
  // seeds are replicates at one point, not two points.
  test::TempDir dir;
  fx::FakeRun by_count;
  by_count.write(dir / "runs" / "count");
  fx::FakeRun by_depth;
  by_depth.seed = 2;
  by_depth.spec["particles"].erase("count");
  by_depth.spec["particles"]["bed_depth_over_d"] = 20;
  by_depth.write(dir / "runs" / "depth");
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("at 1 scene point"), std::string::npos) << r.output;
  auto csv = read_csv(dir / "report" / "contact_models.csv");
  Row net = find_row(csv, {{"quantity", "net_tangential_N"}});
  EXPECT_EQ(net["seeds"], "2");
}

TEST(Report, ClaimVerdictsFollowTheDragRule) {
  test::TempDir dir;
  fx::FakeRun paper;  // net -3e-4 ± 5e-5 at the Table 1 scene: reproduced
  paper.spec = fx::table1_spec();
  paper.write(dir / "runs" / "paper");
  fx::FakeRun elsewhere = paper;  // the same model at another scene, drag upward: an extension only
  elsewhere.spec = fx::small_spec();
  elsewhere.net = 3e-4;
  elsewhere.write(dir / "runs" / "paper_w15");
  fx::FakeRun up;  // upward drag: not reproduced
  up.spec = fx::table1_spec();
  up.model = "hertz_mindlin";
  up.net = 3e-4;
  up.write(dir / "runs" / "hertz");
  fx::FakeRun zero;  // interval contains 0: inconclusive
  zero.spec = fx::table1_spec();
  zero.backend = "box2d";
  zero.model = "box2d_rigid_impulse";
  zero.net = -1e-5;
  zero.net_half = 4e-5;
  zero.write(dir / "runs" / "box2d");
  write_claims(dir / "claims.md", {{"drag_down", "`wall_shear.net_tangential_N` interval entirely < 0", "interval half-width ≤ 50 % of |value|"},
                                   {"j_zero_frictionless_wall", "run with mu = 0", "J ± 20 % of the baseline J"},
                                   {"made_up", "anything", "1"}});
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "claims.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_text(dir / "report" / "report.md");
  const auto line = md.substr(md.find("| drag_down |"), md.find('\n', md.find("| drag_down |")) - md.find("| drag_down |"));
  // Columns: the reference first, then by label: box2d/..., native/hertz_mindlin.
  const auto p = line.find("**reproduced**"), b = line.find("**inconclusive**"), h = line.find("**not reproduced**");
  ASSERT_NE(p, std::string::npos) << line;
  ASSERT_NE(b, std::string::npos) << line;
  ASSERT_NE(h, std::string::npos) << line;
  EXPECT_LT(p, b);
  EXPECT_LT(b, h);
  EXPECT_NE(line.find("50 % of \\|value\\|"), std::string::npos) << "pipes inside a cell survive: " << line;
  const auto jz = md.substr(md.find("| j_zero_frictionless_wall |"));
  EXPECT_NE(jz.substr(0, jz.find('\n')).find("**no data**"), std::string::npos);
  // The off-scene run is listed as an extension with its own verdict and does not decide the claim.
  auto items = read_csv(dir / "report" / "claims.csv");
  Row ext = find_row(items, {{"claim", "drag_down"}, {"configuration", "native/paper_linear"}, {"scope", "extension"}});
  ASSERT_FALSE(ext.empty());
  EXPECT_EQ(ext["verdict"], "not reproduced");
  Row named = find_row(items, {{"claim", "drag_down"}, {"configuration", "native/paper_linear"}, {"scope", "named scene"}});
  EXPECT_EQ(named["verdict"], "reproduced");
  const auto mu = md.substr(md.find("| made_up |"));
  EXPECT_NE(mu.substr(0, mu.find('\n')).find("**no evaluator**"), std::string::npos);
  Row up_item = find_row(items, {{"claim", "drag_down"}, {"configuration", "native/hertz_mindlin"}});
  EXPECT_EQ(up_item["verdict"], "not reproduced");
}

TEST(Report, FrictionlessWallClaimReadsTheWallBandDirection) {
  test::TempDir dir;
  fx::FakeRun base;  // μ_pw = 1
  base.spec = fx::table1_spec();
  base.write(dir / "runs" / "mu1");
  fx::FakeRun smooth = base;
  smooth.spec["materials"]["particle_wall"]["mu"] = 0.0;
  smooth.direction = "none";
  smooth.write(dir / "runs" / "mu0");
  write_claims(dir / "claims.md", {{"j_zero_frictionless_wall", "wall-band direction none", "J ± 20 % of the baseline J"}});
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "claims.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto items = read_csv(dir / "report" / "claims.csv");
  Row jz = find_row(items, {{"claim", "j_zero_frictionless_wall"}});
  EXPECT_EQ(jz["verdict"], "reproduced") << jz["note"];
  EXPECT_EQ(jz["scope"], "named scene");
  EXPECT_EQ(jz["point"], "P1");  // μ_pw = 0 sorts first
  // A wall flow at μ_pw = 0 refutes the claim.
  smooth.direction = "down";
  smooth.write(dir / "runs" / "mu0");
  r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  items = read_csv(dir / "report" / "claims.csv");
  EXPECT_EQ(find_row(items, {{"claim", "j_zero_frictionless_wall"}})["verdict"], "not reproduced");
}

TEST(Report, SmallAlphaWidthClaimNeedsTheDoublingPair) {
  test::TempDir dir;
  fx::FakeRun a;  // α = 10/50 = 0.2, w = 10 ± 1
  a.spec["container"]["width_over_d"] = 50;
  a.spec["particles"].erase("count");
  a.spec["particles"]["bed_depth_over_d"] = 10;
  a.w = 10;
  a.write(dir / "runs" / "w50");
  write_claims(dir / "claims.md", {{"w_constant_small_alpha", "w/d interval within 10 ± 3 d, and a doubling", "w ± 1.5 d"}});
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "claims.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string md = read_text(dir / "report" / "report.md");
  auto line = md.substr(md.find("| w_constant_small_alpha |"));
  EXPECT_NE(line.substr(0, line.find('\n')).find("**inconclusive**"), std::string::npos) << line.substr(0, line.find('\n'));

  fx::FakeRun b = a;  // W doubled at the same α: w = 10.5 ± 1, change 5 % ± 14 %
  b.spec["container"]["width_over_d"] = 100;
  b.spec["particles"]["bed_depth_over_d"] = 20;
  b.w = 10.5;
  b.write(dir / "runs" / "w100");
  r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  md = read_text(dir / "report" / "report.md");
  line = md.substr(md.find("| w_constant_small_alpha |"));
  EXPECT_NE(line.substr(0, line.find('\n')).find("**reproduced**"), std::string::npos) << line.substr(0, line.find('\n'));
  // The pair also makes a Fig. 2 series (α ≤ 0.2).
  auto fig2 = read_csv(dir / "report" / "fig2_width.csv");
  ASSERT_EQ(fig2.size(), 2u);
  EXPECT_EQ(fig2[0]["series"], "α ≤ 0.2");
  EXPECT_EQ(fig2[1]["W_over_d"], "100");
}

TEST(Report, NullsAndInapplicableBlocksRenderAsNotAvailable) {
  test::TempDir dir;
  fx::FakeRun run;
  run.displacement_csv = false;
  json rec = run.record();
  rec["observables"]["convection"] = {{"applicable", false}, {"reason", "no measured cycles"}};
  rec["observables"]["wall_shear"]["net_tangential_N"] = nullptr;
  rec["observables"]["wall_shear"]["ci95"]["impulse_down_Ns"] = nullptr;
  rec["observables"]["wall_shear"]["ci95"]["down_up_ratio"] = {nullptr, nullptr};
  rec["observables"]["wall_shear"]["tangential_N"][1] = nullptr;
  rec["observables"].erase("wall_contacts");
  rec["observables"]["displacement_field"] = {{"applicable", false}};
  std::filesystem::create_directories(dir / "runs" / "a");
  test::write_json(dir / "runs" / "a" / "result.json", rec);
  write_claims(dir / "claims.md", {{"drag_down", "entirely < 0", "50 %"}, {"onsets_rising", "rising > falling", "±20 %"}});
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "claims.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("| net side-wall drag (cycle-mean F_t) [N] | n/a; 0 seeds, 0 cycles |"), std::string::npos) << md;
  EXPECT_NE(md.find("| direction at the left wall | n/a;"), std::string::npos);
  EXPECT_NE(md.find("2.5e-05 [n/a]"), std::string::npos);  // value without interval
  EXPECT_NE(md.find("| wall-contact onsets while rising (flight) [1/cycle] | n/a;"), std::string::npos);
  auto line = md.substr(md.find("| drag_down |"));
  EXPECT_NE(line.substr(0, line.find('\n')).find("**no data**"), std::string::npos);
  EXPECT_NE(md.find("no runs for this figure (no displacement_field"), std::string::npos);
}

TEST(Report, UnfinishedAndUnreadableRunsAreSkippedAndListed) {
  test::TempDir dir;
  fx::FakeRun ok;
  ok.write(dir / "runs" / "ok");
  fx::FakeRun bad = ok;
  bad.status = "unstable";
  bad.seed = 2;
  bad.write(dir / "runs" / "unstable");
  std::filesystem::create_directories(dir / "runs" / "broken");
  std::ofstream(dir / "runs" / "broken" / "result.json") << "{\"status\": \"ok\",";
  fx::FakeRun dup = ok;  // same configuration, point and seed as "ok"
  dup.write(dir / "runs" / "zz_copy");
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 run(s)"), std::string::npos) << r.output;
  const std::string md = read_text(dir / "report" / "report.md");
  const std::string skipped = md.substr(md.find("## Skipped"));
  EXPECT_NE(skipped.find("status \"unstable\""), std::string::npos) << skipped;
  EXPECT_NE(skipped.find("unreadable JSON"), std::string::npos) << skipped;
  EXPECT_NE(skipped.find("duplicate of"), std::string::npos) << skipped;

  // A missing input is bad input (exit 2), an input without any result.json too.
  auto missing = test::run_shaker("report '" + (dir / "nope").string() + "' --out '" + (dir / "r2").string() + "'");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  std::filesystem::create_directories(dir / "empty");
  auto empty = test::run_shaker("report '" + (dir / "empty").string() + "' --out '" + (dir / "r3").string() + "'");
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
}

TEST(Report, SweepFiguresNeedASweep) {
  test::TempDir dir;
  fx::FakeRun base;
  base.write(dir / "runs" / "a");
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("no runs for this figure (no configuration has a sweep of the container width"), std::string::npos);
  EXPECT_NE(md.find("no runs for this figure (no configuration has a sweep of the vibration amplitude"), std::string::npos);
  EXPECT_TRUE(read_csv(dir / "report" / "fig3_amplitude.csv").empty());

  for (double a : {0.6, 1.2}) {  // an amplitude sweep of the same scene
    fx::FakeRun s = base;
    s.spec["vibration"]["amplitude_over_d"] = a;
    s.J = a;
    s.write(dir / "runs" / ("amp" + std::to_string(a)));
  }
  r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  md = read_text(dir / "report" / "report.md");
  EXPECT_EQ(md.find("no configuration has a sweep of the vibration amplitude"), std::string::npos);
  auto fig3 = read_csv(dir / "report" / "fig3_amplitude.csv");
  Row amp = find_row(fig3, {{"panel", "a_over_d"}, {"a_over_d", "1.2"}});
  ASSERT_FALSE(amp.empty());
  EXPECT_NEAR(std::stod(amp["J_over_w_d"]), 1.2 / 5, 1e-9);
  EXPECT_EQ(find_row(fig3, {{"panel", "a_over_d"}}).at("configuration"), "native/paper_linear");
  // Fig. 4 data per configuration and phase bin.
  auto shear = read_csv(dir / "report" / "fig4_wall_shear.csv");
  Row bin = find_row(shear, {{"point", "P3"}, {"phase_deg", "225"}});
  EXPECT_NEAR(std::stod(bin["tangential_over_Mg"]), -8e-4 / 0.004, 1e-12);
}

TEST(Report, InclinedWallsFigureFollowsTheLeanAndZeroLeanIsTheVerticalContainer) {
  test::TempDir dir;
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  fx::FakeRun base;
  base.band = -0.09;
  base.hash = "0123456789abcdef";
  base.write(dir / "runs" / "vertical");
  // The same run (seed, scene, final state) again, measuring the surface too: its surface joins the
  // first record's run; one with another final state adds nothing.
  fx::FakeRun again = base;
  again.spec["observables"] = {"surface_profile"};
  again.heap = 1.3;
  again.write(dir / "runs" / "vertical_again");
  fx::FakeRun other = again;
  other.hash = "fedcba9876543210";
  other.heap = 9;
  other.write(dir / "runs" / "vertical_other");
  fx::FakeRun zero = base;  // the same scene with the lean spelt out: the same point, a second seed
  zero.spec["container"]["wall_tilt_deg"] = 0;
  zero.seed = 2;
  // It also measures the surface: what a run measures does not make it another scene.
  zero.spec["observables"].push_back("surface_profile");
  zero.heap = 1.5;
  zero.write(dir / "runs" / "zero");
  for (double t : {5.0, 10.0}) {
    fx::FakeRun s = base;
    s.spec["container"]["wall_tilt_deg"] = t;
    s.band = -0.09 + 0.009 * t;
    s.net = 1e-4;
    s.direction = t == 10 ? "none" : "down";  // the record's own call (one seed)
    s.heap = t == 10 ? -0.2 : NAN;
    s.write(dir / "runs" / ("lean" + std::to_string(t)));
  }
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto rows = read_csv(dir / "report" / "inclined_walls.csv");
  const std::string md = read_text(dir / "report" / "report.md");
  ASSERT_EQ(rows.size(), 3u);
  Row v = find_row(rows, {{"tilt_deg", "0"}});
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v["seeds"], "2");
  EXPECT_NEAR(std::stod(v["band_left_d_per_cycle"]), -0.09, 1e-12);
  Row ten = find_row(rows, {{"tilt_deg", "10"}});
  ASSERT_FALSE(ten.empty());
  EXPECT_NEAR(std::stod(ten["band_right_d_per_cycle"]), 0.0, 1e-12);
  EXPECT_EQ(ten["direction_left"], "none");
  EXPECT_NEAR(std::stod(ten["net_drag_over_Mg"]), 1e-4 / 0.004, 1e-12);
  // The stop: -0.09, -0.045, 0 at 0, 5, 10 degrees reach a tenth (-0.009) at 5 + 0.8 * 5 = 9 degrees,
  // no lean goes up; the drag, -3e-4 N at 0 and +1e-4 N at 5 degrees, changes sign at 3.75 degrees.
  EXPECT_NE(md.find("| 9° ["), std::string::npos) << md;
  EXPECT_NE(md.find("| none in the range | 3.75° ["), std::string::npos) << md;
  // The heap at 0 degrees: seed 2's and seed 1's from its duplicate record; then the largest lean that measured it.
  EXPECT_NEAR(std::stod(v["heap_over_d"]), 1.4, 1e-12);
  EXPECT_TRUE(find_row(rows, {{"tilt_deg", "5"}}).at("heap_over_d").empty());
  EXPECT_NE(md.find("| 1.4 ["), std::string::npos) << md;
  EXPECT_NE(md.find("] → -0.2 [-0.3, -0.1] (10°) |"), std::string::npos) << md;
  EXPECT_NE(md.find("its surface_profile added to that run (the same final_state_hash)"), std::string::npos) << md;
  // The points table tells the leaning walls' points apart.
  EXPECT_NE(md.find("container.wall_tilt_deg=10"), std::string::npos);
}

TEST(Report, DirectionMapCallsEachPointAndFindsItsBoundaries) {
  // Two leans x two shaking strengths: no flow at Γ 1.2, down at vertical walls and reversed at
  // 10° at Γ 2 (the readings chosen so each call of docs/direction_map.md appears once).
  test::TempDir dir;
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  struct P { double tilt, gamma, band, J; };
  for (const P& q : {P{0, 1.2, -0.001, 0.01}, P{0, 2.0, -0.09, 0.3}, P{10, 1.2, 0.002, -0.01}, P{10, 2.0, 0.05, -0.2},
                     P{5, 2.0, -0.02, -0.1}}) {
    fx::FakeRun run;
    run.spec["vibration"] = {{"frequency", 20}, {"gamma", q.gamma}};
    if (q.tilt != 0) run.spec["container"]["wall_tilt_deg"] = q.tilt;
    run.band = q.band, run.band_half = std::abs(q.band) > 0.01 ? 0.01 : 0.004;
    run.J = q.J;
    run.write(dir / "runs" / ("t" + fx_num(q.tilt) + "_g" + fx_num(q.gamma)));
  }
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto csv = read_csv(dir / "report" / "direction_map.csv");
  ASSERT_EQ(csv.size(), 5u);
  auto call = [&](const std::string& tilt, const std::string& gamma) {
    return find_row(csv, {{"tilt_deg", tilt}, {"gamma", gamma}})["direction"];
  };
  EXPECT_EQ(call("0", "1.2"), "none");
  EXPECT_EQ(call("0", "2"), "down");
  EXPECT_EQ(call("10", "2"), "up");
  EXPECT_EQ(call("5", "2"), "unresolved");  // the band says down, J says up
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("between Γ 1.2 (none) and 2 (down)"), std::string::npos) << md;
  EXPECT_NE(md.find("Γ 2: down → unresolved between 0° and 5°"), std::string::npos) << md;
  EXPECT_NE(md.find("θ 10°, Γ 2"), std::string::npos);
}

TEST(Report, ALeanSweepCrossingAGammaSweepIsNoDirectionMap) {
  // A lean sweep at one Γ and a Γ sweep at vertical walls share a scene but make no grid.
  test::TempDir dir;
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  for (auto [tilt, gamma] : {std::pair{0.0, 1.2}, std::pair{0.0, 2.0}, std::pair{5.0, 1.61}, std::pair{10.0, 1.61}}) {
    fx::FakeRun run;
    run.spec["vibration"] = {{"frequency", 20}, {"gamma", gamma}};
    if (tilt != 0) run.spec["container"]["wall_tilt_deg"] = tilt;
    run.band = -0.05;
    run.write(dir / "runs" / ("t" + fx_num(tilt) + "_g" + fx_num(gamma)));
  }
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "report" / "direction_map.csv"));
  EXPECT_NE(read_text(dir / "report" / "report.md").find("no configuration has points over at least two values of Γ"), std::string::npos);
}

TEST(Report, InclinedWallsFitGivesTheStopOfAKnownDecay) {
  test::TempDir dir;
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  // y(θ) = c + (y0 - c) exp(-θ/τ) with y0 = -0.09, τ = 1.5°, c = -0.003: a tenth (-0.009) at
  // θ = τ ln((y0 - c) / (0.1 y0 - c)) = 1.5 ln(14.5) = 4.011°.
  for (double t : {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 10.0, 20.0}) {
    fx::FakeRun s;
    s.spec["container"]["wall_tilt_deg"] = t;
    s.band = -0.003 - 0.087 * std::exp(-t / 1.5);
    s.band_half = 0.002;
    s.write(dir / "runs" / ("lean" + std::to_string(t)));
  }
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto rows = read_csv(dir / "report" / "inclined_fit.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["points"], "10");
  EXPECT_NEAR(std::stod(rows[0]["tau_deg"]), 1.5, 1e-3);
  EXPECT_NEAR(std::stod(rows[0]["stop_deg"]), 1.5 * std::log(14.5), 1e-2);
  EXPECT_LT(std::stod(rows[0]["stop_lo"]), 1.5 * std::log(14.5));
  EXPECT_GT(std::stod(rows[0]["stop_hi"]), 1.5 * std::log(14.5));
  EXPECT_EQ(rows[0]["reversal_deg"], "");  // the level keeps the flow's sign
  EXPECT_EQ(rows[0]["flows_at_zero"], "yes");
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("| 4.01° ["), std::string::npos) << md;
}

TEST(Report, FindingsAndTheVerdictMatrixComeFirstAndFollowTheData) {
  test::TempDir dir;
  fx::FakeRun ref;  // the Table 1 scene, walls going down, drag downward
  ref.spec = fx::table1_spec();
  ref.band = -0.09;
  ref.write(dir / "runs" / "ref");
  fx::FakeRun still = ref;  // another model: no resolved wall flow, drag still downward
  still.model = "viscous_coulomb";
  still.band = 0.001;
  still.band_half = 0.01;
  still.direction = "none";
  still.write(dir / "runs" / "vc");
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_EQ(md.find("# Does the contact model change the convection?"), 0u) << md.substr(0, 300);
  const auto findings = md.find("## Findings"), matrix = md.find("## The paper's claims, per configuration"),
             answer = md.find("## Wall-band flow and side-wall drag");
  ASSERT_NE(findings, std::string::npos);
  EXPECT_LT(findings, answer);
  EXPECT_NE(md.find("the bed goes down at both side walls under native/paper_linear"), std::string::npos) << md.substr(0, 2000);
  EXPECT_NE(md.find("no wall flow is resolved under native/viscous_coulomb"), std::string::npos);
  EXPECT_NE(md.find("a downward drag comes without wall flow under native/viscous_coulomb"), std::string::npos);
  if (matrix != std::string::npos) {  // the claims file of the source tree was found
    EXPECT_LT(matrix, answer);
    EXPECT_NE(md.find("| `drag_down` | ✓ | ✓ |"), std::string::npos) << md.substr(matrix, 1500);
  }
  const std::string html = read_text(dir / "report" / "report.html");
  EXPECT_NE(html.find("<div id=\"findings\""), std::string::npos);
  EXPECT_LT(html.find("<div id=\"findings\""), html.find("<details"));
}

TEST(Report, Fig4ShadesTheReferenceConfigurationsWindows) {
  if (!gnuplot_present()) GTEST_SKIP() << "gnuplot not installed";
  test::TempDir dir;
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  fx::FakeRun ref;
  // Four 90-degree bins: flight, flight, impact, rest (majority of each bin's steps).
  ref.wall_shear_csv = "phase_deg,tangential_N,flight_fraction,impact_fraction,rest_fraction\n"
                       "45,0,1,0,0\n135,0,0.6,0.4,0\n225,0,0.2,0.5,0.3\n315,0,0,0.1,0.9\n";
  ref.write(dir / "runs" / "ref");
  fx::FakeRun other = ref;
  other.model = "hertz_mindlin";
  other.wall_shear_csv.clear();
  other.write(dir / "runs" / "hm");
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("shaded: flight (blue) and impact (orange), the fixed phase windows of native/paper_linear"), std::string::npos);
}

TEST(Report, HtmlIsSelfContainedWithInlinePlots) {
  test::TempDir dir;
  fx::FakeRun paper;
  paper.write(dir / "runs" / "paper");
  fx::FakeRun b2 = paper;
  b2.backend = "box2d";
  b2.model = "box2d_rigid_impulse";
  b2.write(dir / "runs" / "box2d");
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_text(dir / "report" / "report.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "fig1_displacement_native_paper_linear.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "fig1_displacement_box2d_box2d_rigid_impulse.csv"));
  if (!gnuplot_present()) GTEST_SKIP() << "gnuplot not installed: plots are not drawn";
  EXPECT_NE(html.find("<svg"), std::string::npos);
  // Ids of different plots do not collide (gnuplot uses the same ids in every SVG), and no id
  // repeats within the page (gnuplot writes an error-bar plot's group id twice).
  EXPECT_EQ(html.find("id='gpPt0'"), std::string::npos);
  std::map<std::string, int> ids;
  static const std::regex id_re(R"re(\bid=(["'])([^"']*)\1)re");
  for (std::sregex_iterator it(html.begin(), html.end(), id_re), end; it != end; ++it) ++ids[(*it)[2].str()];
  for (const auto& [id, n] : ids) EXPECT_EQ(n, 1) << id;
}

TEST(Report, EveryPlotIsAlsoAStandaloneSvgFile) {
  if (!gnuplot_present()) GTEST_SKIP() << "gnuplot not installed: plots are not drawn";
  test::TempDir dir;
  fx::FakeRun paper;
  paper.write(dir / "runs" / "paper");
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = read_text(dir / "report" / "fig4_1.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(r.output.find("SVG file(s)"), std::string::npos) << r.output;
}

TEST(Report, WithoutGnuplotTheTablesRenderAndPlotsAreSkipped) {
  test::TempDir dir;
  fx::FakeRun paper;
  paper.write(dir / "runs" / "paper");
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (dir / "none.md").string());
  fx::EnvGuard gp("SHAKER_GNUPLOT", (dir / "no-gnuplot").string());
  auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("plots skipped"), std::string::npos) << r.output;
  const std::string html = read_text(dir / "report" / "report.html");
  EXPECT_EQ(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("Plots were skipped"), std::string::npos);
  EXPECT_NE(html.find("plot skipped"), std::string::npos);
  EXPECT_NE(html.find("net side-wall drag"), std::string::npos);
}

TEST(Report, ReadsTheCommittedBaselineRecord) {
  // A real record (schema of src/run/run.cpp), not a synthetic one: the numbers pass through unchanged.
  const auto base = test::source_dir() / "results" / "baseline";
  if (!std::filesystem::exists(base / "native" / "result.json")) GTEST_SKIP() << "no committed baseline result";
  // Only the Table 1 record: results/baseline also holds control runs at other scene points, and
  // the rows of this test must not depend on which point the report happens to list first.
  test::TempDir dir;
  std::filesystem::create_directories(dir / "runs");
  std::filesystem::copy(base / "native", dir / "runs" / "native", std::filesystem::copy_options::recursive);
  fx::EnvGuard claims("SHAKER_CLAIMS_FILE", (test::source_dir() / "docs" / "claims.md").string());
  auto r = test::run_shaker("report '" + (dir / "runs").string() + "' --out '" + (dir / "report").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json rec = test::read_json(base / "native" / "result.json");
  auto csv = read_csv(dir / "report" / "contact_models.csv");
  Row net = find_row(csv, {{"configuration", "native/paper_linear"}, {"quantity", "net_tangential_N"}});
  ASSERT_FALSE(net.empty());
  // CSV numbers carry 10 significant digits.
  const double v = rec["observables"]["wall_shear"]["net_tangential_N"].get<double>();
  const double lo = rec["observables"]["wall_shear"]["ci95"]["net_tangential_N"][0].get<double>();
  EXPECT_NEAR(std::stod(net["value"]), v, 1e-9 * std::abs(v));
  EXPECT_NEAR(std::stod(net["lo"]), lo, 1e-9 * std::abs(lo));
  Row dirl = find_row(csv, {{"quantity", "direction_left"}});
  EXPECT_EQ(dirl["value"], rec["observables"]["convection"]["left"]["direction"].get<std::string>());
  // Fig. 1 keeps every visited bin of the run's field.
  std::size_t visited = 0;
  for (const auto& b : read_csv(base / "native" / "displacement_field.csv")) visited += std::stod(b.at("n")) > 0;
  EXPECT_EQ(read_csv(dir / "report" / "fig1_displacement_native_paper_linear.csv").size(), visited);
  auto fig4 = read_csv(dir / "report" / "fig4_wall_shear.csv");
  EXPECT_EQ(fig4.size(), 72u);
  if (std::filesystem::exists(test::source_dir() / "docs" / "claims.md")) {
    auto items = read_csv(dir / "report" / "claims.csv");
    EXPECT_FALSE(find_row(items, {{"claim", "drag_down"}}).empty());
  }
}

}  // namespace
}  // namespace shaker
