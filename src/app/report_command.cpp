#include <algorithm>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "report/report.h"

namespace shaker {

int command_report(const ReportArgs& a) {
  std::vector<std::filesystem::path> dirs(a.dirs.begin(), a.dirs.end());
  report::ReportSummary s = report::write_report(dirs, a.out);  // SpecError -> exit 2 in cli_main
  auto count = [&](const std::string& ext) {
    return std::count_if(s.files.begin(), s.files.end(), [&](const std::string& f) {
      return f.size() > ext.size() && f.compare(f.size() - ext.size(), ext.size(), ext) == 0;
    });
  };
  std::cout << "report: " << s.runs << " run(s) in " << s.configurations << " configuration(s) at " << s.points
            << " scene point(s), " << s.skipped << " skipped"
            << (s.work_precision_runs ? "; " + std::to_string(s.work_precision_runs) + " work-precision run(s)" : std::string())
            << (s.stability_maps ? "; " + std::to_string(s.stability_maps) + " stability map(s)" : std::string())
            << (s.plots ? "" : "; plots skipped (no gnuplot)") << "\n"
            << "wrote " << (std::filesystem::path(a.out) / "report.html").string() << ", report.md and "
            << count(".csv") << " CSV and " << count(".svg") << " SVG file(s)\n";
  return kExitOk;
}

}  // namespace shaker
