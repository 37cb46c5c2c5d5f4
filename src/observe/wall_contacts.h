#pragma once
// Side-wall contacts against phase, and side-wall collision onsets per cycle while the bed rises,
// falls, or rests relative to the container (docs/observables.md, "wall_contacts").
//
// The bed's motion relative to the container comes from BedMotion (momentum integrated from the
// wall loads, re-anchored at each phase-0 frame): a step is "impact" or "resting" in BedMotion's
// impact and rest windows; a flight step is "rising" when the bed's centre-of-mass velocity
// relative to the container u > 0 and "falling" when u <= 0. The impact is its own class: it is
// neither free fall nor rest, and counting it with either decides a rising-against-falling
// comparison by definition. Onsets are given per cycle, per second of each class and per degree,
// with each class's share of the wall-contact time; `rising_vs_falling` compares the classes under
// four definitions (counts or rates, the impact apart or counted as falling).

#include <string>
#include <utility>
#include <vector>

#include "observe/bed_motion.h"
#include "observe/block_stats.h"
#include "observe/observer.h"
#include "observe/phase_bins.h"
#include "util/state_archive.h"

namespace shaker {

class WallContacts : public Observer {
 public:
  enum Motion { Rising = 0, Falling = 1, Resting = 2, Impact = 3 };
  static constexpr int kMotions = 4;

  explicit WallContacts(int bins = kPhaseBins) : bins_(bins) {}
  std::string name() const override { return "wall_contacts"; }
  bool needs_wall_loads() const override { return true; }
  int frames_per_cycle() const override { return 1; }  ///< momentum anchor
  void begin(const RunContext& ctx) override;
  void on_step(const StepSample& s) override;
  void on_frame(const Frame& f) override { motion_.on_frame(f); }
  nlohmann::json finish() override;
  std::vector<std::pair<std::string, std::string>> files() const override;

  void persist(StateArchive& a) override {
    a.nest("bed_motion", [&](StateArchive& s) { motion_.persist(s); });
    a("bin_steps", bin_steps_), a("contacts", contacts_), a("onsets", onsets_), a("contacts_lr", contacts_lr_);
    a("class_onsets", class_onsets_), a("class_steps", class_steps_), a("class_contacts", class_contacts_);
    a("onsets_lr", onsets_lr_), a("steps_seen", steps_seen_);
  }
 private:
  int bins_;
  RunContext ctx_;
  bool applicable_ = false;
  long spc_ = 0, cycles_ = 0;
  BedMotion motion_;
  std::vector<long> bin_steps_;
  std::vector<double> contacts_, onsets_;       ///< [cycle][bin]: sum of active contacts, onsets (both walls)
  std::vector<double> contacts_lr_;             ///< [bin][2] sums over all cycles (left, right)
  std::vector<double> class_onsets_, class_steps_;  ///< [cycle][motion]
  std::vector<double> class_contacts_;          ///< [cycle][motion]: sum over steps of active contacts
  std::vector<double> onsets_lr_;               ///< [cycle][2]
  std::vector<long> steps_seen_;
  std::string csv_;
};

}  // namespace shaker
