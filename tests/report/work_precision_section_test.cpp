// The bed-level work-precision section of `shaker report` (docs/work_precision.md): error measures
// against a known reference, the noise-floor rule, the Box2D model gap against the native reference,
// missing references, time to ε, the work axis, and the ingest rule that keeps these runs out of the
// general tables.

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "report/fake_runs.h"
#include "results/result_set.h"
#include "study/work_precision/compare.h"
#include "study/work_precision/errors.h"
#include "study/work_precision/runs.h"
#include "report/work_precision_section.h"
#include "support/test_support.h"

namespace shaker {
namespace {

namespace fx = test::report_fixture;
using test::read_text;
namespace rp = report;
using nlohmann::json;

std::size_t idx(rp::BedObs o) { return static_cast<std::size_t>(o); }

fx::FakeWpRun native_at(double fraction, int seed = 1) {
  fx::FakeWpRun r;
  r.fraction = fraction;
  r.seed = seed;
  r.steps_per_cycle = std::round(1427.0 / fraction);
  return r;
}

fx::FakeWpRun box2d_at(double spc, int seed = 1) {
  fx::FakeWpRun r;
  r.backend = "box2d";
  r.box2d = {{"steps_per_cycle", spc}};
  r.seed = seed;
  r.steps_per_cycle = spc;
  r.dt_s = 0.05 / spc;
  return r;
}

std::string dir_name(const fx::FakeWpRun& r) {
  return r.backend + "_" + (r.backend == "native" ? std::to_string(r.fraction) : r.box2d.dump()) + "_s" + std::to_string(r.seed);
}

/// Writes the runs under DIR/work_precision/<name>/ and loads DIR.
rp::ResultSet load(const test::TempDir& dir, const std::vector<fx::FakeWpRun>& runs) {
  int k = 0;
  for (const auto& r : runs) r.write(dir / ("work_precision/" + std::to_string(k++) + "_" + dir_name(r)));
  return rp::load_result_set({dir.path()}, dir / "report");
}

const rp::WpComparison& comparison(const std::vector<rp::WpComparison>& cs, const std::string& id) {
  for (const auto& c : cs)
    if (c.id == id) return c;
  throw std::runtime_error("no comparison " + id);
}

/// The row of `c` whose run has this knob value and seed.
const rp::BedErrors& errors_of(const rp::WpSet& s, const rp::WpComparison& c, const std::string& value, const std::string& seed = "1") {
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    const auto& w = s.runs[static_cast<std::size_t>(c.rows[r])];
    if (w.value == value && w.rec->seed == seed) return c.errors[r];
  }
  throw std::runtime_error("no row " + value);
}

/// Cells of the settings table row with this comparison label prefix and knob value.
std::vector<std::string> table_row(const rp::WorkPrecisionSection& sec, const std::string& against, const std::string& value) {
  for (const auto& row : sec.figure.tables.at(0).rows)
    if (row.size() > 3 && row[0].rfind(against, 0) == 0 && row[3] == value) return row;
  return {};
}

TEST(ReportWorkPrecision, ErrorsAgainstAKnownReferenceHaveTheirClosedForms) {
  fx::FakeWpRun ref, run;
  run.floor_offset = 0.02 * ref.mg;  // RMS of a constant offset = the offset
  run.wall_offset = -0.004 * ref.mg;
  run.ke_scale = 1.1;                 // RMS(0.1 ke) / RMS(ke) = 0.1
  run.takeoff = 47.5;
  ref.landing = 359;
  run.landing = 1;                    // 2° apart on the circle
  run.net = ref.net + 0.003 * ref.mg;
  run.w = 7.5;
  run.h = 12.5;
  run.J = 0.36;                       // left + right: 0.72 against 0.6
  const rp::BedErrors e = rp::bed_errors(run.record(), ref.record());
  EXPECT_NEAR(e[idx(rp::BedObs::FloorProfile)].value, 0.02, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::WallProfile)].value, 0.004, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::KeProfile)].value, 0.1, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::Takeoff)].value, 2.5, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::Landing)].value, 2.0, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::NetDrag)].value, 0.003, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::W)].value, 1.5, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::H)].value, 0.5, 1e-12);
  EXPECT_NEAR(e[idx(rp::BedObs::J)].value, 0.2, 1e-12);

  // A profile is compared in the run's own bed weights: a heavier seed with the same shape is no error.
  fx::FakeWpRun heavy;
  heavy.mg = ref.mg * 1.01;
  EXPECT_NEAR(rp::bed_errors(heavy.record(), ref.record())[idx(rp::BedObs::FloorProfile)].value, 0, 1e-12);

  // bed_state frames a step off the reference's: the profile is interpolated, not refused.
  fx::FakeWpRun shifted;
  shifted.frame_shift_deg = 1.2;
  shifted.ke_scale = 1.1;
  EXPECT_NEAR(rp::bed_errors(shifted.record(), ref.record())[idx(rp::BedObs::KeProfile)].value, 0.1, 2e-3);
  shifted.frame_shift_deg = 3;  // more than half a bin: another binning, not compared
  EXPECT_FALSE(rp::bed_errors(shifted.record(), ref.record())[idx(rp::BedObs::KeProfile)].defined());

  // Missing blocks are undefined with a reason, never a number.
  json bare = run.record();
  bare["observables"].erase("bed_state");
  const rp::BedErrors u = rp::bed_errors(bare, ref.record());
  EXPECT_FALSE(u[idx(rp::BedObs::KeProfile)].defined());
  EXPECT_FALSE(u[idx(rp::BedObs::Takeoff)].why.empty());
  EXPECT_TRUE(u[idx(rp::BedObs::FloorProfile)].defined());
}

TEST(ReportWorkPrecision, RunsUnderWorkPrecisionAreKeptOutOfTheGeneralTables) {
  test::TempDir dir;
  fx::FakeRun general;
  general.write(dir / "runs/baseline");
  for (const auto& r : {native_at(0.1), native_at(0.01), box2d_at(2000), box2d_at(8000)})
    r.write(dir / ("runs/experiments/work_precision/" + dir_name(r)));
  const rp::ResultSet rs = rp::load_result_set({dir / "runs"}, dir / "report");
  EXPECT_EQ(rs.runs.size(), 1u);
  EXPECT_EQ(rs.configs.size(), 1u);  // no Box2D configuration, no knob configurations
  EXPECT_EQ(rs.points.size(), 1u);   // no scene point per dt
  EXPECT_EQ(rs.work_precision.size(), 4u);
  EXPECT_TRUE(rp::is_work_precision_path("a/work_precision/p/result.json"));
  EXPECT_FALSE(rp::is_work_precision_path("a/work_precision_old/p/result.json"));

  // The report lists them among the inputs and gives them their own section, after the figures.
  auto out = test::run_shaker("report '" + (dir / "runs").string() + "' --out '" + (dir / "report").string() + "'");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("work-precision (box2d)"), std::string::npos);
  const auto fig4 = md.find("## Fig. 4"), wp = md.find("## Work-precision (bed level)"), in = md.find("## Inputs");
  ASSERT_NE(wp, std::string::npos);
  EXPECT_LT(fig4, wp);
  EXPECT_LT(wp, in);
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "work_precision_bed.csv"));
  EXPECT_NE(read_text(dir / "report" / "report.html").find("id=\"work_precision\""), std::string::npos);
}

TEST(ReportWorkPrecision, AnErrorAtOrBelowTheReplicateDifferenceReadsBelowNoise) {
  test::TempDir dir;
  fx::FakeWpRun ref = native_at(0.01), rep = native_at(0.01, 2), mid = native_at(0.05), coarse = native_at(0.2);
  rep.floor_offset = 0.01 * ref.mg;     // noise floor of the floor profile: 1 % of Mg
  mid.floor_offset = 0.005 * ref.mg;    // below it
  coarse.floor_offset = 0.04 * ref.mg;  // above it
  const rp::ResultSet rs = load(dir, {coarse, mid, ref, rep});
  const rp::WpSet set = rp::work_precision_runs(rs);
  const auto cs = rp::wp_comparisons(set);
  const auto& n = comparison(cs, "native");
  EXPECT_NEAR(n.noise[idx(rp::BedObs::FloorProfile)], 0.01, 1e-12);
  EXPECT_EQ(n.rows.size(), 2u);  // the reference and the replicate are not rows of their own comparison

  std::vector<rp::OutputFile> files;
  const auto sec = rp::work_precision_section(rs, rp::Gnuplot{}, files);
  const auto mid_row = table_row(sec, "native", "t_c/20");
  const auto coarse_row = table_row(sec, "native", "t_c/5");
  ASSERT_FALSE(mid_row.empty());
  ASSERT_FALSE(coarse_row.empty());
  EXPECT_EQ(mid_row[9], "≤ noise (1)");  // floor profile, % of Mg
  EXPECT_EQ(coarse_row[9], "4");
  EXPECT_EQ(mid_row[10], "≤ noise (0)");  // equal to a zero noise floor: at or below it
  // The CSV keeps the raw error next to the noise floor.
  bool found = false;
  for (const auto& f : files)
    if (f.name == "work_precision_bed.csv")
      found = f.content.find("ladder,dt,t_c/20,") != std::string::npos && f.content.find(",floor_profile,fraction of Mg,0.005,0.01,yes,") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(ReportWorkPrecision, Box2dModelGapIsTakenAgainstTheNativeReference) {
  test::TempDir dir;
  fx::FakeWpRun nref = native_at(0.01), nrep = native_at(0.01, 2);
  fx::FakeWpRun bref = box2d_at(8000), brep = box2d_at(8000, 2), b2k = box2d_at(2000), iters = box2d_at(2000);
  nrep.floor_offset = 0.003 * nref.mg;
  bref.floor_offset = 0.03 * nref.mg;   // Box2D's finest lies 3 % of Mg from native
  brep.floor_offset = 0.034 * nref.mg;  // Box2D noise floor 0.4 %
  b2k.floor_offset = 0.05 * nref.mg;    // 2 % from Box2D's finest, 5 % from native
  iters.box2d = {{"velocity_iterations", 4}, {"position_iterations", 2}};
  iters.floor_offset = 0.04 * nref.mg;
  const rp::ResultSet rs = load(dir, {nref, nrep, bref, brep, b2k, iters});
  const rp::WpSet set = rp::work_precision_runs(rs);
  const auto cs = rp::wp_comparisons(set);
  const auto& self = comparison(cs, "box2d_self");
  const auto& gap = comparison(cs, "box2d_gap");
  ASSERT_TRUE(gap.missing.empty());
  EXPECT_EQ(set.runs[static_cast<std::size_t>(gap.reference)].backend, "native");
  EXPECT_EQ(set.runs[static_cast<std::size_t>(self.reference)].value, "8000");
  const std::size_t f = idx(rp::BedObs::FloorProfile);
  EXPECT_NEAR(errors_of(set, self, "2000")[f].value, 0.02, 1e-12);
  EXPECT_NEAR(errors_of(set, gap, "2000")[f].value, 0.05, 1e-12);
  EXPECT_NEAR(errors_of(set, gap, "8000")[f].value, 0.03, 1e-12);  // Box2D's finest is a row of the gap
  EXPECT_NEAR(errors_of(set, self, "4/2")[f].value, 0.01, 1e-12);  // a knob: its own row, off the ladder
  EXPECT_NEAR(self.noise[f], 0.004, 1e-12);
  EXPECT_NEAR(gap.noise[f], std::sqrt(0.5 * (0.003 * 0.003 + 0.004 * 0.004)), 1e-12);
  EXPECT_EQ(std::count(self.ladder.begin(), self.ladder.end(), self.rows[0]), 1);  // 2000 is on the ladder
  for (int i : self.ladder) EXPECT_TRUE(set.runs[static_cast<std::size_t>(i)].ladder);
}

TEST(ReportWorkPrecision, AMissingReferenceOrReplicateIsStatedNotInvented) {
  test::TempDir dir;
  const rp::ResultSet rs = load(dir, {box2d_at(2000), box2d_at(8000)});
  std::vector<rp::OutputFile> files;
  const auto sec = rp::work_precision_section(rs, rp::Gnuplot{}, files);
  std::string notes;
  for (const auto& n : sec.notes) notes += n + "\n";
  EXPECT_NE(notes.find("Box2D vs native finest (model gap)**: not computed — no native reference"), std::string::npos) << notes;
  EXPECT_NE(notes.find("native vs native finest**: not computed"), std::string::npos);
  EXPECT_NE(notes.find("no error is marked ≤ noise"), std::string::npos);  // Box2D has no second seed
  const auto row = table_row(sec, "Box2D vs Box2D finest", "2000");
  ASSERT_FALSE(row.empty());
  EXPECT_EQ(row[9], "0");  // identical profiles, no noise floor to hide behind
  // No runs at all: the section says so.
  test::TempDir empty;
  fx::FakeRun().write(empty / "runs/p");
  const auto none = rp::work_precision_section(rp::load_result_set({empty / "runs"}, empty / "report"), rp::Gnuplot{}, files);
  EXPECT_NE(none.figure.empty_reason.find("No work-precision runs"), std::string::npos);
}

TEST(ReportWorkPrecision, TimeToEpsilonPicksTheCheapestQualifyingSetting) {
  test::TempDir dir;
  fx::FakeWpRun ref = native_at(0.01), rep = native_at(0.01, 2);
  fx::FakeWpRun a = native_at(0.2), b = native_at(0.1), c = native_at(0.05), d = native_at(0.02);
  rep.floor_offset = 0.001 * ref.mg;
  a.floor_offset = 0.06 * ref.mg;
  b.floor_offset = 0.03 * ref.mg;
  c.floor_offset = 0.01 * ref.mg;
  d.floor_offset = 0.004 * ref.mg;
  const rp::ResultSet rs = load(dir, {a, b, c, d, ref, rep});
  const rp::WpSet set = rp::work_precision_runs(rs);
  const auto cs = rp::wp_comparisons(set);
  const auto& n = comparison(cs, "native");
  const std::size_t f = idx(rp::BedObs::FloorProfile);
  EXPECT_EQ(rp::time_to_eps(set, n, f, 0.05).rfind("t_c/10:", 0), 0u) << rp::time_to_eps(set, n, f, 0.05);
  EXPECT_EQ(rp::time_to_eps(set, n, f, 0.02).rfind("t_c/20:", 0), 0u);
  EXPECT_EQ(rp::time_to_eps(set, n, f, 0.005).rfind("t_c/50:", 0), 0u);
  EXPECT_EQ(rp::time_to_eps(set, n, f, 0.002).rfind("not reached", 0), 0u);  // the reference itself does not count
  EXPECT_EQ(rp::time_to_eps(set, n, f, 0.0005).rfind("below noise floor resolution", 0), 0u);
  EXPECT_EQ(rp::time_to_eps(set, n, idx(rp::BedObs::Takeoff), 0.5).rfind("t_c/5:", 0), 0u);  // all equal: the coarsest

  // The note on the defaults states the default's numbers, and what is absent.
  std::vector<rp::OutputFile> files;
  const auto sec = rp::work_precision_section(rs, rp::Gnuplot{}, files);
  EXPECT_NE(sec.defaults_note.find("Native default (dt = t_c/10"), std::string::npos) << sec.defaults_note;
  EXPECT_NE(sec.defaults_note.find("floor force profile 3 % of Mg;"), std::string::npos);
  EXPECT_NE(sec.defaults_note.find("No Box2D run at the default"), std::string::npos);
}

TEST(ReportWorkPrecision, BenchTimesArePreferredOverTheRunsWallTime) {
  test::TempDir dir;
  fx::FakeWpRun benched = native_at(0.1), unbenched = native_at(0.01);
  unbenched.wall_time_s = 300;
  unbenched.steps = 2e6;
  benched.write(dir / "work_precision/a");
  unbenched.write(dir / "work_precision/b");
  test::write_json(dir / "work_precision/bench_times.json",
                   {{"points", {{"a", {{"backend", "native"}, {"s_per_simulated_cycle", 0.9}, {"steps_per_cycle", benched.steps_per_cycle},
                                       {"load_average", {1.5, 1.2, 1.1}}}}}}});
  const rp::ResultSet rs = rp::load_result_set({dir.path()}, dir / "report");
  const rp::WpSet set = rp::work_precision_runs(rs);
  ASSERT_EQ(set.runs.size(), 2u);
  for (const auto& w : set.runs) {
    if (w.rec->dir().filename() == "a") {
      EXPECT_DOUBLE_EQ(w.s_per_cycle, 0.9);
      EXPECT_EQ(w.time_source, "bench (load 1.5)");
    } else {
      EXPECT_DOUBLE_EQ(w.s_per_cycle, 300.0 / 2e6 * unbenched.steps_per_cycle);
      EXPECT_EQ(w.time_source, "run wall time (loaded machine)");
    }
  }
}

TEST(ReportWorkPrecision, SettingsAreReadFromTheSpecNotTheDirectoryName) {
  test::TempDir dir;
  fx::FakeWpRun thr = box2d_at(2000);
  thr.box2d = {{"restitution_threshold", 0.01}};
  thr.write(dir / "work_precision/steps_per_cycle=8000");  // a misleading name
  box2d_at(8000).write(dir / "work_precision/x");
  const rp::ResultSet rs = rp::load_result_set({dir.path()}, dir / "report");
  const rp::WpSet set = rp::work_precision_runs(rs);
  ASSERT_EQ(set.rigid.knobs.size(), 1u);
  const auto& k = set.runs[static_cast<std::size_t>(set.rigid.knobs[0])];
  EXPECT_EQ(k.knob, "restitution threshold [m/s]");
  EXPECT_EQ(k.value, "0.01");
  EXPECT_FALSE(k.ladder);
  EXPECT_EQ(set.runs[static_cast<std::size_t>(set.rigid.reference)].value, "8000");
}

}  // namespace
}  // namespace shaker
