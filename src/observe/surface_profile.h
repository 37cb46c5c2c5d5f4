#pragma once
// The bed's free surface at the stroboscopic phase (docs/observables.md, "surface_profile"): its
// height across the container, and the heap, the centre's height above the walls'. It tells a bed
// that convects (a heap or a dip) from one that merely shakes (flat), and a reversal of the rolls
// from their stop, where the wall-band flux alone cannot.
//
// Columns of about 2 d span the container's width at the settled height H (the walls' faces at H,
// so a leaning wall's column follows the wall). Per measured cycle, at phase 0, a column's surface
// is the top y' + d/2 of its highest disc (by centre). Centre: the mean of the columns in the
// middle third of that span; a wall: its two outermost columns (about 4 d).

#include <string>
#include <utility>
#include <vector>

#include "observe/block_stats.h"
#include "observe/observer.h"
#include "util/state_archive.h"

namespace shaker {

class SurfaceProfile : public Observer {
 public:
  static constexpr double kColumnOverD = 2.0;
  static constexpr int kWallColumns = 2;

  std::string name() const override { return "surface_profile"; }
  int frames_per_cycle() const override { return 1; }
  void begin(const RunContext& ctx) override;
  void on_frame(const Frame& f) override;
  nlohmann::json finish() override;
  std::vector<std::pair<std::string, std::string>> files() const override;

  void persist(StateArchive& a) override { a.sized("top", top_); }

 private:
  RunContext ctx_;
  bool applicable_ = false;
  int columns_ = 0;
  double x_left_ = 0, column_width_ = 0;  ///< m, container frame
  std::vector<double> top_;               ///< [cycle][column] surface height (m), NaN: empty column
  std::string csv_;
};

}  // namespace shaker
