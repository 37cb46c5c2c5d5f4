#pragma once
// Observable "frames": particle frames for ParaView and OVITO (docs/frames.md). Per frame a .vtp of
// the discs (id, radius, velocity, spin, contact count, which walls a disc touches) and a .vtp of
// the container's walls at that instant, both indexed by a .pvd time series; optionally a LAMMPS
// text dump. Frames are taken at evenly spaced phases of each measured cycle of the chosen range
// and written as they come (each file atomically); the indexes are written at the end, so a run
// that stops early leaves frames but no index that claims more than exists.

#include <string>
#include <vector>

#include "observe/observer.h"

namespace shaker {

class ParticleFrames : public Observer {
 public:
  std::string name() const override { return "frames"; }
  int frames_per_cycle() const override { return per_cycle_; }
  ParticleFrames() = default;
  ParticleFrames(const ParticleFrames&) = delete;
  ParticleFrames& operator=(const ParticleFrames&) = delete;
  /// A run that ends without finish() (an error) and without a checkpoint to continue from leaves
  /// no partial dump behind.
  ~ParticleFrames() override;
  bool needs_wall_tangential() const override { return true; }
  void begin(const RunContext& ctx) override;
  void on_frame(const Frame& f) override;
  nlohmann::json finish() override;
  /// A checkpoint holds the frames written so far; a restore removes those a killed run wrote after it.
  void persist(StateArchive& a) override;

 private:
  void write_frame(const Frame& f);
  RunContext ctx_;
  FrameSpec spec_;
  int per_cycle_ = 0;
  long last_cycle_ = 0;
  long spc_ = 0;
  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> particles_, container_;
  long frames_ = 0;
  bool wall_force_known_ = false;
  bool finished_ = false, checkpointed_ = false;
  std::string dump_tmp_;
};

}  // namespace shaker
