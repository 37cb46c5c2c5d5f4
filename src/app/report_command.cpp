#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "report/report.h"

namespace shaker {

int command_report(const ReportArgs& a) {
  std::vector<std::filesystem::path> dirs(a.dirs.begin(), a.dirs.end());
  report::ReportSummary s = report::write_report(dirs, a.out);  // SpecError -> exit 2 in cli_main
  std::cout << "report: " << s.runs << " run(s) in " << s.configurations << " configuration(s) at " << s.points
            << " scene point(s), " << s.skipped << " skipped" << (s.plots ? "" : "; plots skipped (no gnuplot)") << "\n"
            << "wrote " << (std::filesystem::path(a.out) / "report.html").string() << ", report.md and "
            << s.files.size() - 2 << " CSV file(s)\n";
  return kExitOk;
}

}  // namespace shaker
