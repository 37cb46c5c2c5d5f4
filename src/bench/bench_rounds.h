#pragma once
// Several bench configurations timed in alternating rounds in one process (round 1: A B C, round
// 2: A B C, ...): a machine that switches between speed states, or runs one core slower than
// another for minutes, then slows every configuration alike, so only figures timed in turn are
// compared. A configuration is a scene on a backend with a thread count, optionally pinned to one
// CPU, timed either here or by another shaker binary (a subprocess per round, for A/B of builds).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "scene/scene.h"

namespace shaker {

struct BenchConfiguration {
  std::string label;            ///< how the configuration is named in the table, e.g. "threads=2 cpu=1"
  nlohmann::json identity;      ///< fields naming it in the JSON (point, sets, threads, cpu, binary)
  nlohmann::json spec;          ///< the plain scene spec (handed to another binary)
  std::string spec_file;        ///< where the spec came from (the figures' "spec")
  Scene scene;
  const BackendEntry* backend = nullptr;
  int threads = 1;
  int cpu = -1;                 ///< < 0: not pinned
  std::string other_binary;     ///< empty: timed in this process
};

struct BenchRoundsOptions {
  int rounds = 1, repeats = 1, cycles = 2;
  bool allow_unstable = false;  ///< passed to another binary (this process's scenes carry their own)
  /// Called before each configuration of each round (progress lines); may be empty.
  std::function<void(int round, const BenchConfiguration&)> on_start;
};

/// Times the configurations and returns
///   {"rounds", "repeats_per_round", "cycles_per_repeat", "host", "build", "version",
///    "configurations": [ identity + bench_figures (over every repeat of every round) +
///                        {"label", "rounds", "round_min_ns_per_particle_step",
///                         "round_min_ns_per_particle_step_with_observers"} ]}.
/// A configuration timed by another binary has that binary's figures per round instead (its
/// "ns_per_particle_step" min and median over the rounds' minima, and its own "version").
/// Beds are built when first timed and dropped after the last round, so one round of many
/// configurations (a sweep) holds one bed at a time.
nlohmann::json run_bench_rounds(const std::vector<BenchConfiguration>& configurations, const BenchRoundsOptions& options);

/// The text table of run_bench_rounds' JSON: per configuration, min and median ns per particle-step
/// with and without observers.
std::string format_bench_rounds(const nlohmann::json& rounds);

}  // namespace shaker
