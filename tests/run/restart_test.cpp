// Restart: a run stopped right after a checkpoint and continued gives the bits of the run that was
// never stopped (native: every observer's block, the CSVs, the frames and the final state); a sweep's
// settle cache and the stopping rule's shared warm-up change no number; a bed saved settled starts
// another run exactly (native) or from its particles (Box2D, which says so).

#include <fstream>

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "run/run.h"
#include "scene/saved_state.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

/// A small bed with every observer (frames in both formats): 60 discs, 2 warm-up and 6 measured cycles.
nlohmann::json small_bed() {
  nlohmann::json s = test::read_json(test::source_dir() / "experiments/baseline.json");
  s["particles"] = {{"count", 60}, {"diameter", {{"min", 0.0009}, {"max", 0.0011}}}, {"density", 2500}};
  s["container"] = {{"width_over_d", 10}, {"wall_height_over_d", 40}};
  s["run"] = {{"settle", {{"min_time", 0.02}, {"max_time", 0.5}}}, {"warmup_cycles", 3}, {"measure_cycles", 6}};
  s["observables"] = {"displacement_field", "convection", "wall_shear", "wall_contacts", "bed_state",
                      "momentum_closure", "surface_profile", "stability_audit", "frames"};
  s["frames"] = {{"per_cycle", 2}, {"formats", {"vtp", "lammps"}}};
  return s;
}

/// The small bed with only these observers.
nlohmann::json small_bed(const std::vector<std::string>& observables) {
  nlohmann::json s = small_bed();
  s["observables"] = observables;
  s.erase("frames");
  return s;
}

RunOutcome run(const nlohmann::json& spec, const std::filesystem::path& out, RunOptions opt = {}) {
  opt.quiet = true;
  opt.out_dir = out;
  Scene scene = parse_scene(spec);
  return run_scene(scene, find_backend(scene.backend, "/backend"), opt);
}

/// The parts of two records that must agree bit for bit (not the wall time or the restart note).
void expect_same_numbers(const nlohmann::json& a, const nlohmann::json& b) {
  EXPECT_EQ(a["final_state_hash"], b["final_state_hash"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  nlohmann::json sa = a["settle"], sb = b["settle"];
  sa.erase("from_state"), sb.erase("from_state");  // a bed from a state file names it
  EXPECT_EQ(sa.dump(), sb.dump());
  EXPECT_EQ(a["settled_height_m"], b["settled_height_m"]);
  const nlohmann::json diff = nlohmann::json::diff(a["observables"], b["observables"]);
  std::string where;
  for (std::size_t k = 0; k < diff.size() && k < 6; ++k) where += " " + diff[k]["path"].get<std::string>();
  EXPECT_TRUE(diff.empty()) << diff.size() << " differences in the observables:" << where;
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(std::filesystem::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

/// The same files beside result.json, with the same bytes (CSVs, frames, the LAMMPS dump, the ParaView series).
void expect_same_files(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::vector<std::string> fa = files_in(a), fb = files_in(b);
  ASSERT_EQ(fa, fb);
  for (const auto& f : fa) {
    if (f == "result.json") continue;
    EXPECT_EQ(test::read_text(a / f), test::read_text(b / f)) << f;
  }
}

TEST(Restart, ARunStoppedAfterEachCheckpointAndContinuedHasTheBitsOfTheUninterruptedRun) {
  test::TempDir dir;
  const nlohmann::json spec = small_bed();
  const RunOutcome whole = run(spec, dir / "whole");
  ASSERT_EQ(whole.exit_code, 0);

  // Checkpoints every 2 cycles: settled, warm-up 2/3, measuring 0, 2, 4. Stop after the first and
  // after every later one, each continuation starting from the last checkpoint of the one before.
  RunOptions opt;
  opt.checkpoint_every = 2;
  const std::filesystem::path out = dir / "stopped";
  int stops = 0;
  for (;; ++stops) {
    opt.interrupt_after_checkpoints = 1;
    opt.threads = 1 + stops % 2;  // a checkpoint taken on one thread continues on two, and back
    try {
      run(spec, out, opt);
    } catch (const RunInterrupted&) {
      ASSERT_TRUE(std::filesystem::exists(out / "checkpoint.state"));
      // A killed process may have written frames after its last checkpoint: the continuation
      // writes them again, and a dump longer than at the checkpoint is cut back.
      std::ofstream(out / "frames" / ".frames.lammpstrj.tmp", std::ios::app) << "ITEM: TIMESTEP\n999\n";
      std::ofstream(out / "frames" / "particles_000099.vtp") << "debris";
      continue;
    }
    break;
  }
  EXPECT_EQ(stops, 5);
  EXPECT_FALSE(std::filesystem::exists(out / "checkpoint.state"));  // removed with the record written
  const nlohmann::json continued = test::read_json(out / "result.json");
  expect_same_numbers(whole.result, continued);
  EXPECT_EQ(continued["restart"]["from"], "checkpoint");
  EXPECT_EQ(continued["restart"]["exact"], true);
  expect_same_files(dir / "whole", out);
}

TEST(Restart, ACheckpointWhoseFramesDumpWasCutIsDroppedAndTheRunStartsAfresh) {
  test::TempDir dir;
  const nlohmann::json spec = small_bed();
  const RunOutcome whole = run(spec, dir / "whole");
  ASSERT_EQ(whole.exit_code, 0);
  // Stopped after its fourth checkpoint (measuring, 2 cycles in), then the LAMMPS dump the
  // checkpoint continues is emptied: the observers cannot continue it, the bed could.
  RunOptions opt;
  opt.checkpoint_every = 2;
  opt.interrupt_after_checkpoints = 4;
  const std::filesystem::path out = dir / "cut";
  EXPECT_THROW(run(spec, out, opt), RunInterrupted);
  ASSERT_TRUE(std::filesystem::exists(out / "frames" / ".frames.lammpstrj.tmp"));
  std::filesystem::resize_file(out / "frames" / ".frames.lammpstrj.tmp", 0);
  opt.interrupt_after_checkpoints = 0;
  const RunOutcome again = run(spec, out, opt);
  ASSERT_EQ(again.exit_code, 0);
  const nlohmann::json r = test::read_json(out / "result.json");
  EXPECT_EQ(r["restart"]["dropped"], "checkpoint");
  EXPECT_NE(r["restart"]["note"].get<std::string>().find("shorter than when the checkpoint was taken"), std::string::npos)
      << r["restart"];
  expect_same_numbers(whole.result, r);
  expect_same_files(dir / "whole", out);
  EXPECT_FALSE(std::filesystem::exists(out / "checkpoint.state"));
}

TEST(Restart, ACheckpointOfAnotherSpecIsNotUsed) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear"});
  RunOptions opt;
  opt.checkpoint_every = 2;
  opt.interrupt_after_checkpoints = 3;
  EXPECT_THROW(run(spec, dir / "out", opt), RunInterrupted);
  spec["vibration"]["amplitude_over_d"] = 1.2;  // another run: its checkpoint does not apply
  const RunOutcome other = run(spec, dir / "out");
  EXPECT_FALSE(other.result.contains("restart"));
  EXPECT_EQ(other.result["final_state_hash"], run(spec, dir / "fresh").result["final_state_hash"]);
}

TEST(Restart, TheSettleCacheGivesTheBitsOfSettlingEveryPointAndIsUsedByTheSecond) {
  test::TempDir dir;
  nlohmann::json a = small_bed({"wall_shear", "convection"}), b = a;
  b["vibration"]["amplitude_over_d"] = 1.3;  // a sweep over the amplitude settles one bed
  RunOptions cached;
  cached.settle_cache = dir / "cache";
  const RunOutcome first = run(a, dir / "a", cached);
  EXPECT_FALSE(first.result.contains("restart"));
  const RunOutcome second = run(b, dir / "b", cached);
  ASSERT_TRUE(second.result.contains("restart"));
  EXPECT_EQ(second.result["restart"]["from"], "settle cache");
  EXPECT_EQ(second.result["restart"]["exact"], true);
  expect_same_numbers(second.result, run(b, dir / "b_alone").result);
  // Another friction settles another bed: a new entry, not the first.
  nlohmann::json c = a;
  c["materials"]["particle_wall"]["mu"] = 0.3;
  EXPECT_FALSE(run(c, dir / "c", cached).result.contains("restart"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "cache"), {}), 2);
}

TEST(Restart, EveryRoundOfTheStoppingRuleHasTheBitsOfAPlainRunOfItsLength) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear"});
  spec["run"]["measure_cycles"] = 2;
  // A limit no interval meets: rounds of 2 and 4 cycles, the second from the first's warm-up.
  spec["run"]["until"] = {{"max_cycles", 4}, {"observables.wall_shear.net_tangential_N", {{"ci_half_width_rel", 1e-9}}}};
  const RunOutcome rule = run(spec, dir / "rule");
  ASSERT_EQ(rule.result["stopping"]["measure_cycles"], 4);
  EXPECT_EQ(rule.result["restart"]["from"], "the first round's warm-up");
  nlohmann::json plain = spec;
  plain["run"].erase("until");
  plain["run"]["measure_cycles"] = 4;
  expect_same_numbers(rule.result, run(plain, dir / "plain").result);
}

TEST(Restart, ABedSavedSettledStartsAnotherRunExactlyOnNativeAndFromItsParticlesOnBox2D) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear"});
  RunOptions save;
  save.save_settled = save.save_final = true;
  const RunOutcome whole = run(spec, dir / "whole", save);
  ASSERT_TRUE(std::filesystem::exists(dir / "whole" / "settled.state"));
  ASSERT_TRUE(std::filesystem::exists(dir / "whole" / "final.state"));
  const SavedState settled = read_saved_state(dir / "whole" / "settled.state");
  EXPECT_EQ(settled.phase, "settled");
  EXPECT_EQ(settled.particles.size(), 60u);

  nlohmann::json again = spec;
  again["particles"] = {{"from_state", (dir / "whole" / "settled.state").string()}, {"density", 2500}};
  const RunOutcome from_state = run(again, dir / "again");
  EXPECT_EQ(from_state.result["restart"]["exact"], true) << from_state.result["restart"].dump();
  EXPECT_EQ(from_state.result["final_state_hash"], whole.result["final_state_hash"]);
  expect_same_numbers(from_state.result, whole.result);

  nlohmann::json box2d = again;
  box2d["backend"] = "box2d";
  box2d.erase("time_step");
  const RunOutcome b = run(box2d, dir / "box2d");
  EXPECT_EQ(b.exit_code, 0);
  EXPECT_EQ(b.result["restart"]["exact"], false);
  EXPECT_NE(b.result["restart"]["note"].get<std::string>().find("saved by the native backend"), std::string::npos) << b.result["restart"].dump();
  EXPECT_EQ(b.result["settle"]["from_state"], (dir / "whole" / "settled.state").string());  // not settled again
}

TEST(Restart, ABrokenStateFileIsRefusedNamingTheField) {
  test::TempDir dir;
  nlohmann::json spec = small_bed();
  std::filesystem::create_directories(dir / "a_directory");
  std::ofstream(dir / "garbage.state") << "not cbor at all";
  for (const auto& [file, words] : std::vector<std::pair<std::string, std::string>>{
           {(dir / "a_directory").string(), "is a directory"},
           {(dir / "missing.state").string(), "cannot be read"},
           {(dir / "garbage.state").string(), "not a shaker state file"},
           {"/dev/zero", "not a regular file"}}) {
    spec["particles"] = {{"from_state", file}};
    auto e = test::spec_error_of([&] { parse_scene(spec); });
    ASSERT_TRUE(e) << file;
    EXPECT_EQ(e->path(), "/particles/from_state");
    EXPECT_NE(std::string(e->what()).find(words), std::string::npos) << e->what();
  }
}

TEST(Restart, ABox2DRunContinuesFromItsCheckpointAndSaysItIsNotTheSameBits) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear"});
  spec["backend"] = "box2d";
  spec.erase("time_step");
  RunOptions opt;
  opt.checkpoint_every = 2;
  opt.interrupt_after_checkpoints = 3;
  EXPECT_THROW(run(spec, dir / "out", opt), RunInterrupted);
  opt.interrupt_after_checkpoints = 0;
  const RunOutcome r = run(spec, dir / "out", opt);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.result["restart"]["from"], "checkpoint");
  EXPECT_EQ(r.result["restart"]["exact"], false);
  EXPECT_NE(r.result["restart"]["note"].get<std::string>().find("not the same bits"), std::string::npos);
  EXPECT_EQ(r.result["steps"], run(spec, dir / "whole").result["steps"]);
}

TEST(Restart, ARunKilledMidwayGoesOnFromItsLastCheckpointWhenStartedAgain) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear", "convection"});
  spec["particles"]["count"] = 200;
  spec["container"]["width_over_d"] = 20;
  spec["run"]["measure_cycles"] = 60;
  test::write_json(dir / "s.json", spec);
  const std::string run = "'" + std::string(SHAKER_EXE) + "' run '" + (dir / "s.json").string() + "' --quiet --out ";
  ASSERT_EQ(test::run_shaker("run '" + (dir / "s.json").string() + "' --quiet --out '" + (dir / "whole").string() + "'").exit_code, 0);
  // Killed (SIGKILL) once a checkpoint of the measured cycles is on disk.
  const std::string out = (dir / "killed").string();
  auto killed = test::run_and_kill_when(run + "'" + out + "' --checkpoint-every 5",
                                       "[ -f '" + out + "/checkpoint.state' ] && [ $(stat -c %s '" + out +
                                           "/checkpoint.state') -gt 0 ] && grep -q measuring '" + out + "/checkpoint.state'",
                                       600, 0.05, 0.3);
  ASSERT_TRUE(std::filesystem::exists(dir / "killed" / "checkpoint.state")) << killed.output;
  ASSERT_FALSE(std::filesystem::exists(dir / "killed" / "result.json"));
  auto again = test::run_command(run + "'" + out + "' --checkpoint-every 5");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const nlohmann::json a = test::read_json(dir / "whole" / "result.json"), b = test::read_json(dir / "killed" / "result.json");
  EXPECT_EQ(b["restart"]["from"], "checkpoint");
  expect_same_numbers(a, b);
  EXPECT_FALSE(std::filesystem::exists(dir / "killed" / "checkpoint.state"));
}

}  // namespace
}  // namespace shaker

namespace shaker {
namespace {

TEST(SettleCache, TwoPointsOfOneBedRunAtOnceSettleItOnceAndGiveTheBitsOfSettlingEach) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear"});
  spec["sweep"] = {{"vibration.amplitude_over_d", {1.0, 1.2}}};
  test::write_json(dir / "s.json", spec);
  const std::string run = "run '" + (dir / "s.json").string() + "' --quiet --jobs 2 --out ";
  ASSERT_EQ(test::run_shaker(run + "'" + (dir / "cached").string() + "'").exit_code, 0);
  ASSERT_EQ(test::run_shaker(run + "'" + (dir / "alone").string() + "' --no-settle-cache").exit_code, 0);
  int from_cache = 0, points = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "cached")) {
    if (!std::filesystem::exists(e.path() / "result.json")) continue;
    ++points;
    const nlohmann::json a = test::read_json(e.path() / "result.json");
    const nlohmann::json b = test::read_json(dir / "alone" / e.path().filename() / "result.json");
    if (a.contains("restart") && a["restart"]["from"] == "settle cache") ++from_cache;
    EXPECT_FALSE(b.contains("restart"));
    expect_same_numbers(a, b);
  }
  EXPECT_EQ(points, 2);
  EXPECT_EQ(from_cache, 1);  // the second waited for the first's bed instead of settling its own
}

}  // namespace
}  // namespace shaker

namespace shaker {
namespace {

/// The state file with its neighbour list's partners cut short, its key intact.
void damage_list(const std::filesystem::path& file) {
  SavedState s = read_saved_state(file);
  nlohmann::json& j = s.backend_state["neighbour_list"]["j"];
  std::vector<std::uint8_t> bytes = j.get_binary();
  bytes.resize(bytes.size() / 2 / 4 * 4);
  j = nlohmann::json::binary(bytes, 4);
  write_saved_state(file, s);
}

TEST(Restart, ADamagedBedIsRefusedNamingTheFieldAndADamagedCheckpointIsDropped) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear"});
  RunOptions save;
  save.save_settled = true;
  const RunOutcome whole = run(spec, dir / "whole", save);
  damage_list(dir / "whole" / "settled.state");
  nlohmann::json again = spec;
  again["particles"] = {{"from_state", (dir / "whole" / "settled.state").string()}, {"density", 2500}};
  auto e = test::spec_error_of([&] { run(again, dir / "again"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->path(), "/particles/from_state");
  EXPECT_NE(std::string(e->what()).find("neighbour list"), std::string::npos) << e->what();

  RunOptions opt;
  opt.checkpoint_every = 2;
  opt.interrupt_after_checkpoints = 4;
  EXPECT_THROW(run(spec, dir / "stopped", opt), RunInterrupted);
  damage_list(dir / "stopped" / "checkpoint.state");
  opt.interrupt_after_checkpoints = 0;
  const RunOutcome continued = run(spec, dir / "stopped", opt);
  EXPECT_EQ(continued.result["restart"]["dropped"], "checkpoint");
  expect_same_numbers(whole.result, continued.result);  // started afresh
}

}  // namespace
}  // namespace shaker

namespace shaker {
namespace {

TEST(StateCommand, SaysWhatAStateFileHoldsAndRefusesOneThatIsNot) {
  test::TempDir dir;
  nlohmann::json spec = small_bed({"wall_shear"});
  test::write_json(dir / "s.json", spec);
  ASSERT_EQ(test::run_shaker("run '" + (dir / "s.json").string() + "' --quiet --save-state settled --out '" + (dir / "o").string() + "'").exit_code, 0);
  auto text = test::run_shaker("state '" + (dir / "o" / "settled.state").string() + "'");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("60 discs"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("exact into a native scene"), std::string::npos) << text.output;
  auto json = test::run_shaker("state --json '" + (dir / "o" / "settled.state").string() + "'");
  ASSERT_EQ(json.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["phase"], "settled");
  EXPECT_EQ(j["particles"], 60);
  auto bad = test::run_shaker("state '" + (dir / "s.json").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("not a shaker state file"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace shaker
