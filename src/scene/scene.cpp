#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shaker {

double ParticleSpec::d_mean() const {
  if (nominal_d_mean > 0) return nominal_d_mean;
  if (list.empty()) return 0.5 * (d_min + d_max);
  double s = 0;
  for (const auto& p : list) s += p.d;
  return s / static_cast<double>(list.size());
}

double VibrationSpec::gamma(double g) const {
  double w = 2 * std::numbers::pi * frequency;
  return g > 0 ? amplitude * w * w / g : 0;
}

bool Scene::wants(const std::string& observable) const {
  return std::find(observables.begin(), observables.end(), observable) != observables.end();
}

}  // namespace shaker
