#include "run/measure_loop.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "contact/contact_law.h"

namespace shaker {

MeasureLoop::MeasureLoop(Backend& backend, std::vector<std::unique_ptr<Observer>>& observers, long spc)
    : backend_(backend), observers_(observers), spc_(spc) {
  loads_ = std::any_of(observers.begin(), observers.end(), [](auto& o) { return o->needs_wall_loads(); });
  for (auto& o : observers) {
    std::vector<long> v;
    for (int j = 0; j < o->frames_per_cycle(); ++j)
      v.push_back(static_cast<long>(std::floor(static_cast<double>(j) * static_cast<double>(spc) / o->frames_per_cycle())));
    schedules_.push_back(v);
  }
  backend_.record_wall_loads(loads_);
  if (std::any_of(observers.begin(), observers.end(), [](auto& o) { return o->needs_wall_tangential(); }))
    backend_.report_wall_tangential(true);
}

void MeasureLoop::deliver_frames(long cycle, long step_in_cycle, bool final_frame) {
  bool read = false;
  for (std::size_t k = 0; k < observers_.size(); ++k) {
    const auto& sch = schedules_[k];
    bool wants = final_frame ? !sch.empty() : std::binary_search(sch.begin(), sch.end(), step_in_cycle);
    if (!wants) continue;
    if (!read) backend_.read_state(state_), read = true;
    Frame f;
    f.cycle = cycle;
    f.step_in_cycle = step_in_cycle;
    f.t = backend_.time();
    f.phase = 2 * std::numbers::pi * static_cast<double>(step_in_cycle) / static_cast<double>(spc_);
    f.container = backend_.container();
    f.state = &state_;
    observers_[k]->on_frame(f);
  }
}

void MeasureLoop::run(long cycles, double* contacts, void (*on_cycle)(void*, long), void* user, long first_cycle) {
  // The steps of a cycle before which some observer takes a frame: the backend advances in
  // stretches between them (several steps a call let it keep its threads busy across steps).
  std::vector<long> frame_steps;
  for (const auto& s : schedules_) frame_steps.insert(frame_steps.end(), s.begin(), s.end());
  std::sort(frame_steps.begin(), frame_steps.end());
  frame_steps.erase(std::unique(frame_steps.begin(), frame_steps.end()), frame_steps.end());
  const double two_pi = 2 * std::numbers::pi;
  for (long c = first_cycle; c < cycles && !backend_.failure(); ++c) {
    long k = 0;  // steps of this cycle done
    const auto after_step = [&] {
      ++k;
      if (contacts) *contacts += static_cast<double>(backend_.contact_count());
      if (observers_.empty()) return;
      StepSample smp;
      smp.cycle = c;
      smp.step_in_cycle = k;
      smp.t = backend_.time();
      smp.phase = two_pi * static_cast<double>(k) / static_cast<double>(spc_);
      if (smp.phase >= two_pi) smp.phase -= two_pi;
      smp.container = backend_.container();
      smp.loads = loads_ ? &backend_.wall_loads() : nullptr;
      for (auto& o : observers_) o->on_step(smp);
    };
    std::function<void()> hook;
    if (contacts || !observers_.empty()) hook = after_step;
    while (k < spc_ && !backend_.failure()) {
      if (!frame_steps.empty()) deliver_frames(c, k, false);
      const auto next = std::upper_bound(frame_steps.begin(), frame_steps.end(), k);
      const long until = next == frame_steps.end() ? spc_ : std::min(*next, spc_);
      const long taken = backend_.advance(until - k, hook);
      if (!hook) k += taken;  // else the hook counted them
    }
    if (on_cycle) on_cycle(user, c);
  }
  if (!frame_steps.empty() && !backend_.failure()) deliver_frames(cycles, 0, true);
}

RunContext make_run_context(const Scene& scene, const Backend& backend, long spc, double settled_height) {
  ParticleState s;
  backend.read_state(s);
  RunContext ctx;
  ctx.scene = &scene;
  ctx.dt = backend.dt();
  ctx.steps_per_cycle = spc;
  const bool vibrated = scene.vibration.active();
  ctx.period = vibrated ? 1.0 / scene.vibration.frequency : 0;
  ctx.omega = vibrated ? 2 * std::numbers::pi * scene.vibration.frequency : 0;
  ctx.amplitude = scene.vibration.amplitude;
  ctx.particles = static_cast<int>(s.size());
  ctx.d_mean = scene.particles.d_mean();
  ctx.width = scene.container.present ? scene.container.width : 0;
  for (double m : s.m) ctx.bed_mass += m;
  ctx.gravity = scene.gravity;
  ctx.mu_pw = resolve_contact(scene).pw.mu;
  ctx.settled_height = settled_height;
  ctx.measure_cycles = vibrated ? scene.run.measure_cycles : 0;
  return ctx;
}

}  // namespace shaker
