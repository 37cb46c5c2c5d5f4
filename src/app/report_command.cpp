#include <iostream>

#include "app/cli.h"
#include "app/commands.h"

namespace shaker {

int command_report(const ReportArgs&) {
  std::cerr << "shaker report: not built yet\n";
  return kExitInternal;
}

}  // namespace shaker
