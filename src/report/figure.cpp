#include "report/figure.h"

namespace shaker::report {

std::string config_colour(int config) {
  // Colour-blind-safe (Okabe-Ito) order; the reference (index 0) is black.
  static const char* c[] = {"#000000", "#E69F00", "#0072B2", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#999999"};
  return c[static_cast<std::size_t>(config) % (sizeof c / sizeof c[0])];
}

int config_point_type(int config) {
  // Filled and open squares, circles, triangles, diamonds, pentagons: ten distinct markers.
  static const int pt[] = {5, 7, 9, 13, 15, 4, 6, 8, 12, 14};
  return pt[static_cast<std::size_t>(config) % (sizeof pt / sizeof pt[0])];
}

int config_dash(int config) { return config < 8 ? 1 : 2 + (config / 8) % 3; }

}  // namespace shaker::report
