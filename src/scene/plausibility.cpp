#include "scene/plausibility.h"

#include <cmath>

#include "util/number_format.h"

namespace shaker {

std::vector<PlausibilityWarning> plausibility_warnings(const Scene& s) {
  std::vector<PlausibilityWarning> out;
  auto warn = [&](const char* field, std::string message) { out.push_back({field, std::move(message)}); };
  const double d = s.particles.d_mean();
  // Vibrated beds in practice: grains of 10 µm to 10 mm, densities of polymers to metals, Γ of a
  // few, frequencies of tens to hundreds of hertz.
  if (d >= 0.1)
    warn("particles.diameter", "a mean diameter of " + format_number(d, "%.4g") +
                                   " m is a boulder (granular beds: 10 µm to 10 mm): did you give millimetres as metres?");
  else if (d > 0 && d <= 1e-6)
    warn("particles.diameter", "a mean diameter of " + format_number(d, "%.4g") +
                                   " m is a colloid, where cohesion rules and none of the contact models applies: did you "
                                   "give micrometres as millimetres?");
  const double rho = s.particles.density;
  if (rho < 100 || rho > 25000)
    warn("particles.density", "a density of " + format_number(rho, "%.4g") +
                                  " kg/m^3 is outside solids' 100-25 000 kg/m^3: did you give g/cm^3 or kg/L?");
  if (s.vibration.active()) {
    const double gamma = s.vibration.gamma(s.gravity);
    if (gamma > 20)
      warn("vibration.amplitude", "Γ = a (2π f)^2 / g = " + format_number(gamma, "%.4g") +
                                      " turns a deep bed into a granular gas (convection studies: Γ of 1 to 10): is "
                                      "the amplitude in metres, or is the diameter too large?");
    if (s.vibration.frequency > 1000)
      warn("vibration.frequency", "f = " + format_number(s.vibration.frequency, "%.4g") +
                                      " Hz is above shakers' range (tens to hundreds of hertz): did you give an angular "
                                      "frequency, or rad/s for Hz?");
    if (s.container.present && s.vibration.amplitude > 0.5 * s.container.wall_height)
      warn("vibration.amplitude", "the amplitude " + format_number(s.vibration.amplitude, "%.4g") +
                                      " m is more than half the walls' height " +
                                      format_number(s.container.wall_height, "%.4g") + " m");
  }
  if (s.container.present && d > 0 && s.container.width / d < 5)
    warn("container.width", "the floor is " + format_number(s.container.width / d, "%.3g") +
                                " mean diameters wide: the walls' boundary layers (about 10 d each) fill the container");
  return out;
}

}  // namespace shaker
