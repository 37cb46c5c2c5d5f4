#pragma once
// `shaker precision`: contact-level work-precision study. Runs the closed-form
// contact cases of contact_precision.h on a ladder of time steps for each backend, writes
// DIR/contact_precision.csv and prints a Markdown table (or JSON).

#include <string>

namespace shaker {

struct PrecisionArgs {
  std::string backend;  ///< empty: every backend
  std::string out = "out";
  bool json = false;
  int repeat = 3;
};

int command_precision(const PrecisionArgs&);

}  // namespace shaker
