#include "study/machine_time/machine_time.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "run/run_state.h"
#include "scene/scene_json.h"

namespace shaker {

namespace {

struct Record {
  std::string experiment, backend, settle_key;
  bool exact = false;
  int rounds = 1;
  double machine_s = 0, settle_step_s = 0, warm_step_s = 0;  ///< the last two per round
};

std::string experiment_of(const std::filesystem::path& dir, const std::filesystem::path& record_dir) {
  const std::filesystem::path rel = std::filesystem::relative(record_dir, dir);
  if (rel.empty() || rel == ".") return std::filesystem::absolute(dir).lexically_normal().filename().string();
  return rel.begin()->string();
}

}  // namespace

std::vector<MachineTimeRow> machine_time(const std::vector<std::filesystem::path>& dirs,
                                         const std::vector<std::string>& exact_restart,
                                         std::vector<std::string>* skipped) {
  std::vector<Record> records;
  for (const auto& dir : dirs) {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_regular_file(dir / "result.json")) files.push_back(dir / "result.json");
    if (std::filesystem::is_directory(dir))
      for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.path().filename() == "result.json" && e.path().parent_path() != dir) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        std::ifstream in(f);
        const nlohmann::json r = nlohmann::json::parse(in);
        Record rec;
        rec.experiment = experiment_of(dir, f.parent_path());
        rec.backend = r.at("backend").get<std::string>();
        const Scene scene = parse_scene(r.at("spec").at("source"));
        const double dt = r.at("dt_s").get<double>();
        const double step_s = r.value("particles", 0) * r.value("ns_per_particle_step", 0.0) * 1e-9;
        const nlohmann::json& settle = r.value("settle", nlohmann::json::object());
        const double settle_steps = settle.is_object() ? settle.value("time_s", 0.0) / dt : 0;
        const double warm_steps = static_cast<double>(scene.run.warmup_cycles) * r.value("steps_per_cycle", 0L);
        rec.settle_step_s = settle_steps * step_s;
        rec.warm_step_s = warm_steps * step_s;
        rec.machine_s = r.value("wall_time_s", 0.0);
        if (r.contains("stopping")) {
          rec.rounds = std::max<int>(1, static_cast<int>(r["stopping"].value("rounds", nlohmann::json::array()).size()));
          rec.machine_s = r["stopping"].value("machine_time_s", rec.machine_s);
        }
        rec.exact = std::find(exact_restart.begin(), exact_restart.end(), rec.backend) != exact_restart.end();
        rec.settle_key = settle_cache_key(scene, rec.backend, dt, false);
        records.push_back(rec);
      } catch (const std::exception& e) {  // not a record this build reads
        if (skipped) skipped->push_back(f.string() + ": " + e.what());
      }
    }
  }
  std::map<std::pair<std::string, std::string>, MachineTimeRow> rows;
  std::set<std::string> seen_beds;
  for (const Record& rec : records) {
    MachineTimeRow& row = rows[{rec.experiment, rec.backend}];
    row.experiment = rec.experiment, row.backend = rec.backend;
    ++row.runs;
    row.rounds += rec.rounds;
    row.machine_s += rec.machine_s;
    row.run_s.push_back(rec.machine_s);
    row.settle_s += rec.rounds * rec.settle_step_s;
    row.warmup_s += rec.rounds * rec.warm_step_s;
    const bool first_of_bed = seen_beds.insert(rec.experiment + "/" + rec.settle_key).second;
    if (first_of_bed) ++row.settled_beds;
    if (!rec.exact) continue;
    row.rounds_saving_s += (rec.rounds - 1) * (rec.settle_step_s + rec.warm_step_s);
    if (!first_of_bed) row.cache_saving_s += rec.settle_step_s;
  }
  std::vector<MachineTimeRow> out;
  for (auto& [k, row] : rows) out.push_back(row);
  return out;
}

}  // namespace shaker
