#include "report/report.h"

#include "util/atomic_write.h"
#include "study/claims/claims.h"
#include "report/gnuplot_svg.h"
#include "report/html_report.h"
#include "report/markdown_report.h"
#include "report/report_content.h"
#include "results/result_set.h"
#include "util/spec_error.h"

namespace shaker::report {

namespace fs = std::filesystem;

ReportSummary write_report(const std::vector<fs::path>& dirs, const fs::path& out) {
  ResultSet rs = load_result_set(dirs, out);
  if (rs.files_found == 0 && rs.stability_maps.empty())
    throw SpecError("dirs", "no result.json or stability map found under the given directories");
  ClaimVerdicts claims = evaluate_claims(rs, read_claims(locate_claims(dirs)));
  const Gnuplot gp = Gnuplot::detect();
  std::vector<OutputFile> files;
  ReportContent rc = build_content(rs, claims, gp, files);
  // Each plot also as a file (fig4_1.svg, ...), for documents that link images.
  std::vector<const Figure*> figs;
  for (const auto& fig : rc.figures) figs.push_back(&fig);
  figs.push_back(&rc.work_precision.figure);
  for (const Figure* fig : figs)
    for (std::size_t k = 0; k < fig->panels.size(); ++k)
      if (!fig->panels[k].svg.empty())
        files.push_back({fig->id + "_" + std::to_string(k + 1) + ".svg", standalone_svg(fig->panels[k].svg)});
  files.push_back({"report.md", markdown_report(rc)});
  files.push_back({"report.html", html_report(rc)});
  fs::create_directories(out);
  ReportSummary s;
  for (const auto& f : files) {
    write_file_atomic(out / f.name, f.content);
    s.files.push_back(f.name);
  }
  s.runs = rs.runs.size();
  s.skipped = rs.skipped.size();
  s.configurations = rs.configs.size();
  s.points = rs.points.size();
  s.work_precision_runs = rs.work_precision.size();
  s.stability_maps = rs.stability_maps.size();
  s.plots = gp.available();
  return s;
}

}  // namespace shaker::report
