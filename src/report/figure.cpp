#include "report/figure.h"

namespace shaker::report {

std::string config_colour(int config) {
  // Colour-blind-safe (Okabe-Ito) order; the reference (index 0) is black.
  static const char* c[] = {"#000000", "#E69F00", "#0072B2", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#999999"};
  return c[static_cast<std::size_t>(config) % (sizeof c / sizeof c[0])];
}

}  // namespace shaker::report
