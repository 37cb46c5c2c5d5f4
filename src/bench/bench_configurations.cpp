#include "bench/bench_configurations.h"

#include <filesystem>

#include "run/sweep.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"

namespace shaker {

namespace {

/// "a=1,b=[2,3]" -> {"a=1", "b=[2,3]"}: commas inside brackets or braces belong to a value.
std::vector<std::string> split_variant(const std::string& v) {
  std::vector<std::string> parts(1);
  int depth = 0;
  for (char c : v) {
    depth += (c == '[' || c == '{') - (c == ']' || c == '}');
    if (c == ',' && depth == 0)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  for (const auto& p : parts)
    if (p.find('=') == std::string::npos)
      throw SpecError("--variant", "expected json.path=value[,json.path=value...], got \"" + v + "\"");
  return parts;
}

}  // namespace

std::vector<BenchConfiguration> bench_configurations(const std::string& file, const BenchSelection& a,
                                                     const FindBackend& find_backend) {
  nlohmann::json base = load_json_file(file);
  for (const auto& s : a.sets) apply_override(base, s);
  const bool sweep = is_sweep(base);
  std::vector<SweepPoint> points = expand_sweep(base, a.backend);
  if (points.empty()) throw SpecError("--backend", "no point of the sweep uses backend \"" + a.backend + "\"");
  std::vector<std::string> variants = a.variants.empty() ? std::vector<std::string>{""} : a.variants;
  std::vector<int> cpus = a.cpus.empty() ? std::vector<int>{-1} : a.cpus;
  std::vector<std::string> binaries = {""};
  binaries.insert(binaries.end(), a.compare.begin(), a.compare.end());
  // With --compare, this binary is timed as the others are, by its own `bench --json` in a fresh
  // process each round: two identical binaries, one timed in this process (its bed kept across
  // rounds) and one as a subprocess, differed by about 5 % (docs/bench.md).
  const std::string self = a.compare.empty() ? "" : std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<BenchConfiguration> list;
  for (const auto& p : points)
    for (const auto& v : variants)
      for (int t : a.threads)
        for (int cpu : cpus)
          for (const auto& bin : binaries) {
            BenchConfiguration c;
            c.spec = p.spec;
            std::vector<std::string> sets = v.empty() ? std::vector<std::string>{} : split_variant(v);
            for (const auto& s : sets) apply_override(c.spec, s);
            c.spec_file = file;
            c.scene = parse_scene(c.spec);
            c.scene.allow_unstable = a.allow_unstable;  // creating the backend runs its time-step check
            c.backend = &find_backend(c.scene.backend, a.backend.empty() ? "/backend" : "--backend");
            c.threads = t;
            c.cpu = cpu;
            c.other_binary = bin.empty() ? self : bin;
            std::vector<std::string> label;
            if (sweep) {
              label.push_back(p.id);
              c.identity["point"] = p.id;
              c.identity["values"] = p.values;
            }
            if (!v.empty()) label.push_back(v);
            c.identity["sets"] = sets;
            if (a.threads.size() > 1) label.push_back("threads=" + std::to_string(t));
            if (cpu >= 0) label.push_back("cpu=" + std::to_string(cpu));
            c.identity["cpu"] = cpu >= 0 ? nlohmann::json(cpu) : nlohmann::json();
            if (!a.compare.empty()) label.push_back(bin.empty() ? "this binary" : bin);
            c.identity["binary"] = bin;
            for (const auto& part : label) c.label += (c.label.empty() ? "" : " ") + part;
            if (c.label.empty()) c.label = file;
            list.push_back(std::move(c));
          }
  return list;
}

}  // namespace shaker
