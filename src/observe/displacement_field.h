#pragma once
// Fig. 1: the mean displacement per cycle of the particles, binned at their start position
// (docs/observables.md, "displacement_field"). Stroboscopic frames at phase 0, container frame;
// square-ish bins of 2 d_mean (the width is divided into round(W / 2d) equal columns).

#include <string>
#include <utility>
#include <vector>

#include "observe/block_stats.h"
#include "observe/observer.h"
#include "observe/stroboscope.h"
#include "util/state_archive.h"

namespace shaker {

class DisplacementField : public Observer {
 public:
  static constexpr double kBinOverD = 2.0;

  struct Bin {
    double x = 0, y = 0;            ///< bin centre (m), container frame
    long n = 0;                     ///< particle-cycle samples started in the bin
    double dx = kNaN, dy = kNaN;    ///< mean displacement per cycle (m)
    double se_dx = kNaN, se_dy = kNaN;
  };

  std::string name() const override { return "displacement_field"; }
  int frames_per_cycle() const override { return 1; }
  void begin(const RunContext& ctx) override;
  void on_frame(const Frame& f) override;
  nlohmann::json finish() override;
  std::vector<std::pair<std::string, std::string>> files() const override;

  /// After finish(): the bins, row-major from the floor (index iy * nx + ix).
  const std::vector<Bin>& bins() const { return out_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

  void persist(StateArchive& a) override {
    a.nest("plan", [&](StateArchive& s) { plan_.persist(s); });
    a.nest("stroboscope", [&](StateArchive& s) { strobe_.persist(s); });
    a("nx", nx_), a("ny", ny_), a("bx", bx_), a("by", by_), a("acc", acc_);
    a("cycle_n", cycle_n_), a("cycle_dx", cycle_dx_), a("cycle_dy", cycle_dy_);
    a("band_n", band_n_), a("band_dy", band_dy_), a("outside", outside_);
  }
 private:
  void make_grid(const Frame& f);

  RunContext ctx_;
  bool applicable_ = false;
  BlockPlan plan_;
  Stroboscope strobe_;
  int nx_ = 0, ny_ = 0;
  double bx_ = 0, by_ = 0;
  std::vector<double> acc_;            ///< per block and bin: n, sum dx, sum dy
  std::vector<double> cycle_n_, cycle_dx_, cycle_dy_;  ///< per cycle: samples, sum dx, sum dy (all particles)
  std::vector<double> band_n_, band_dy_;  ///< per cycle x 3 bands (left < 3 d, middle third, right < 3 d)
  long outside_ = 0;
  std::vector<Bin> out_;
  std::string csv_;
};

}  // namespace shaker
