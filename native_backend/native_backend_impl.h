#pragma once
// The native backend's class, in three parts, each in a file of its own: the adapter (scene ->
// hot arrays, state out: native_backend.cpp), the step's stages (step_stages.cpp: kick-drift,
// list maintenance, force pass, guards) and the threaded advance (threaded_advance.cpp: the
// parallel region that runs them on every thread; the row split is a ThreadSchedule). Included by
// those files only.

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "backend/backend.h"
#include "contact/contact_law.h"
#include "native_backend/force_pass.h"
#include "native_backend/inner_pair_list.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "native_backend/runtime_guard.h"
#include "native_backend/thread_schedule.h"
#include "native_backend/wall_candidates.h"
#include "native_backend/walls.h"
#include "scene/container_motion.h"
#include "scene/scene.h"

namespace shaker::native {

class NativeBackend final : public Backend {
 public:
  NativeBackend(const Scene& s, int threads);

  std::string name() const override { return "native"; }
  double dt() const override { return plan_.dt; }
  double time() const override { return t_; }
  long steps_taken() const override { return steps_; }
  void start_vibration() override { motion_.start(t_), g_t_ = NAN; }
  void step() override;
  long advance(long steps, const std::function<void()>& after_step) override;
  const NumericalFailure* failure() const override { return failure_ ? &*failure_ : nullptr; }
  void read_state(ParticleState& out) const override;
  /// The force pass's own (the same function of t_), so an observer's query each step costs no sine.
  ContainerState container() const override {
    return t_ == g_t_ ? ContainerState{g_.y_floor, g_.v_wall} : ContainerState{motion_.y(t_), motion_.v(t_)};
  }
  void record_wall_loads(bool on) override { record_ = on; loads_.clear(); }
  const WallLoads& wall_loads() const override { return loads_; }
  nlohmann::json active() const override;
  long contact_count() const override { return contacts_; }
  long neighbour_rebuilds() const override { return nl_.rebuilds(); }
  bool report_wall_tangential(bool on) override;
  nlohmann::json save_state() const override;
  RestoreOutcome restore_state(const nlohmann::json& saved) override;

 private:
  // Restart (native_restart.cpp).
  /// What a saved state must share with this backend to be exact; `shaking`: the container's clock
  /// has started (the vibration is then part of it).
  nlohmann::json dynamics_key(bool shaking) const;
  void persist(StateArchive& a);        ///< the members a step carries to the next
  void persist_forces(StateArchive& a);
  void check_restored(std::size_t n) const;  ///< throws StateError for a restored state a step could not use
  // Stages of a step (step_stages.cpp).
  /// Kick (half step) and drift of particles [i0, i1), with the rebuild test; see first_half's comment.
  bool first_half(std::size_t i0, std::size_t i1, bool pending);
  void second_half_kick(std::size_t i0, std::size_t i1);
  void apply_pending_kick();
  /// List maintenance: the re-sort when due, and the stop when a rebuild meets a blown-up state.
  void sort_if_due();
  void sort_spatially();
  void fail_at_rebuild();
  double initial_elastic_energy() const;  ///< J, the normal springs' energy of the initial overlaps
  /// The force pass: its serial preparation, one thread's share of it, and the whole of it.
  /// ForceBlock is the instantiation for the kernels, chosen once per step, never per contact.
  using ForceBlock = void (NativeBackend::*)(int thread);
  void prepare_forces();
  ForceBlock pick_force_block() const;
  template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp, bool Record>
  void force_block(int thread);
  void compute_forces();
  void gather_thread_results();
  /// The guards (and the deferred kick) at the end of a step.
  void end_step();

  // The threaded advance (threaded_advance.cpp).
  void advance_threads(long steps, const std::function<void()>& after_step);  // see advance
  bool first_half_fused(int thread);
  bool first_half_boundary();

  Scene scene_;
  ResolvedContact law_;
  PairLaw side_law_;  ///< the side walls' law this step (law_.pw, or mu = 0 outside the friction phase windows)
  TimeStepPlan plan_;
  ContainerMotion motion_;
  ParticleArrays p_;
  NeighbourList nl_;
  InnerPairList inner_;  ///< what the one-thread force pass screens (unused on several threads)
  WallContacts wc_;
  WallCandidates wall_candidates_;
  WallGeometry g_;
  GuardLimits limits_;
  WallLoads loads_;
  /// The sub-models the force pass runs: the law's, with the tangential one "none" when no pair
  /// type has friction. Its tangential row decides the history kept.
  ContactModel kernels_;
  bool rotation_ = true;        ///< false when nothing can apply a torque
  bool record_ = false;
  bool kick_pending_ = false;   ///< the last step's second half kick is still to be applied (see step)
  bool ahead_ = false;          ///< inside advance: the particles are already in the next step
  int threads_ = 1;
  ThreadSchedule sched_;                  ///< the row split and the per-thread results (threads > 1)
  std::vector<TouchingPairs> touching_;   ///< per-thread scratch of the pair pass
  std::vector<std::int32_t> id_;          ///< spawn id of each slot (the arrays are re-sorted)
  long sorts_ = 0;
  double r_max_ = 0;                      ///< largest radius (m): the sort's cell is 2 r_max + skin
  double t_ = 0;
  long steps_ = 0;
  long contacts_ = 0;
  long pair_hits_ = 0;  ///< touching pairs of the last one-thread force pass (touching_[0] holds them)
  std::optional<NumericalFailure> failure_;
  double g_t_ = NAN;  ///< the time g_'s floor position and velocity are of (NaN: none)
};

}  // namespace shaker::native
