#include "bench/bench_rounds.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "bench/bed_bench.h"
#include "bench/cpu_pin.h"
#include "bench/other_binary.h"
#include "run/run.h"
#include "util/build_info.h"
#include "util/host_info.h"

namespace shaker {

namespace {

struct Samples {
  std::unique_ptr<BedBench> bed;
  std::vector<CycleTiming> bare, observed;         // every repeat, this process
  std::vector<double> round_bare, round_observed;  // each round's fastest
  nlohmann::json last_other;                       // the other binary's last figures
};

double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void time_here(const BenchConfiguration& c, Samples& s, const BenchRoundsOptions& o) {
  if (!s.bed) s.bed = std::make_unique<BedBench>(c.scene, *c.backend, c.threads);
  double bare = 0, observed = 0;
  for (int k = 0; k < o.repeats; ++k) {  // alternate, so a speed change hits both alike
    s.bare.push_back(s.bed->time_cycles(o.cycles, false));
    s.observed.push_back(s.bed->time_cycles(o.cycles, true));
    bare = k == 0 ? s.bare.back().ns_per_particle_step : std::min(bare, s.bare.back().ns_per_particle_step);
    observed = k == 0 ? s.observed.back().ns_per_particle_step
                      : std::min(observed, s.observed.back().ns_per_particle_step);
  }
  s.round_bare.push_back(bare);
  s.round_observed.push_back(observed);
}

void time_other(const BenchConfiguration& c, Samples& s, const BenchRoundsOptions& o) {
  OtherBinaryBench how{c.other_binary, c.backend->name, c.threads, o.cycles, o.repeats, o.allow_unstable};
  s.last_other = bench_other_binary(how, c.spec);
  s.round_bare.push_back(s.last_other["ns_per_particle_step"]["min"].get<double>());
  s.round_observed.push_back(s.last_other["ns_per_particle_step_with_observers"]["min"].get<double>());
}

nlohmann::json figures_of(const BenchConfiguration& c, const Samples& s, const BenchRoundsOptions& o) {
  nlohmann::json f;
  if (c.other_binary.empty()) {
    f = bench_figures(*s.bed, s.bare, s.observed, o.cycles, c.spec_file);
  } else {
    f = s.last_other;
    f["spec"] = c.spec_file;
    f["repeats"] = o.repeats * o.rounds;
    f["ns_per_particle_step"] = {{"min", min_of(s.round_bare)}, {"median", median_of(s.round_bare)}};
    f["ns_per_particle_step_with_observers"] = {{"min", min_of(s.round_observed)}, {"median", median_of(s.round_observed)}};
  }
  for (auto it = c.identity.begin(); it != c.identity.end(); ++it) f[it.key()] = it.value();
  f["label"] = c.label;
  f["timed_in"] = c.other_binary.empty() ? "this process" : "a subprocess";
  f["rounds"] = s.round_bare.size();
  f["round_min_ns_per_particle_step"] = s.round_bare;
  f["round_min_ns_per_particle_step_with_observers"] = s.round_observed;
  return f;
}

}  // namespace

nlohmann::json run_bench_rounds(const std::vector<BenchConfiguration>& configurations, const BenchRoundsOptions& o) {
  nlohmann::json out = {{"rounds", o.rounds},  {"repeats_per_round", o.repeats}, {"cycles_per_repeat", o.cycles},
                        {"host_at_start", host_info()}, {"build", SHAKER_BUILD_FLAGS}, {"version", git_describe()}};
  std::vector<Samples> samples(configurations.size());
  nlohmann::json list = nlohmann::json::array();
  for (int r = 0; r < o.rounds; ++r) {
    for (std::size_t i = 0; i < configurations.size(); ++i) {
      const BenchConfiguration& c = configurations[i];
      if (o.on_start) o.on_start(r, c);
      CpuPin pin(c.cpu);  // before the bed is built, so a backend's own threads inherit it
      if (c.other_binary.empty())
        time_here(c, samples[i], o);
      else
        time_other(c, samples[i], o);
      if (r + 1 == o.rounds) {
        list.push_back(figures_of(c, samples[i], o));
        samples[i].bed.reset();
      }
    }
  }
  out["configurations"] = list;
  out["host"] = host_info();
  return out;
}

std::string format_bench_rounds(const nlohmann::json& j) {
  std::string s;
  char line[512];
  std::snprintf(line, sizeof line,
                "shaker bench: %zu configuration(s), %d round(s) of %d repeat(s) x %d cycle(s), alternating\n",
                j["configurations"].size(), j["rounds"].get<int>(), j["repeats_per_round"].get<int>(),
                j["cycles_per_repeat"].get<int>());
  s += line;
  std::size_t width = 13;
  for (const auto& c : j["configurations"]) width = std::max(width, c["label"].get<std::string>().size());
  std::snprintf(line, sizeof line, "  %-*s %-7s %9s %7s   %-27s %s\n", static_cast<int>(width), "configuration", "backend",
                "particles", "threads", "ns per particle-step", "with the spec's observers");
  s += line;
  std::snprintf(line, sizeof line, "  %-*s %-7s %9s %7s   %-13s %-13s %-13s %s\n", static_cast<int>(width), "", "", "", "",
                "min", "median", "min", "median");
  s += line;
  for (const auto& c : j["configurations"]) {
    std::snprintf(line, sizeof line, "  %-*s %-7s %9d %7d   %-13.2f %-13.2f %-13.2f %.2f\n", static_cast<int>(width),
                  c["label"].get<std::string>().c_str(), c["backend"].get<std::string>().c_str(), c["particles"].get<int>(),
                  c["threads"].get<int>(), c["ns_per_particle_step"]["min"].get<double>(),
                  c["ns_per_particle_step"]["median"].get<double>(),
                  c["ns_per_particle_step_with_observers"]["min"].get<double>(),
                  c["ns_per_particle_step_with_observers"]["median"].get<double>());
    s += line;
  }
  std::snprintf(line, sizeof line, "  load average %s at start, %s at end; build: %s\n",
                j["host_at_start"].value("load_average", nlohmann::json::array()).dump().c_str(),
                j["host"].value("load_average", nlohmann::json::array()).dump().c_str(), j["build"].get<std::string>().c_str());
  s += line;
  return s;
}

}  // namespace shaker
