#include "report/markdown_report.h"

#include "report/markdown_tables.h"
#include "study/claims/claims.h"

namespace shaker::report {

namespace {

/// A figure after its heading: why it is empty or its caption, its data files, skipped plots, tables.
std::string figure_body(const Figure& f) {
  std::string md;
  if (!f.empty_reason.empty()) md += f.empty_reason + "\n\n";
  else if (!f.caption.empty()) md += f.caption + "\n\n";
  if (!f.csv_files.empty()) {
    md += "Data:";
    for (const auto& c : f.csv_files) md += " `" + c + "`";
    md += "\n\n";
  }
  for (const auto& p : f.panels)
    if (!p.skipped.empty()) md += "- " + p.title + ": plot skipped (" + p.skipped + ")\n";
  for (const auto& t : f.tables) md += markdown_table(t);
  return md + "\n";
}

}  // namespace

std::string markdown_report(const ReportContent& rc) {
  std::string md = "# Does the contact model change the convection?\n\n" + rc.lede + "\n\n## Findings\n\n";
  for (const auto& f : rc.findings) md += "- " + f + "\n";
  if (rc.findings.empty()) md += "- No finished runs to draw findings from.\n";
  md += "\n";
  if (!rc.verdicts.empty()) {
    Table m;
    m.caption = "✓ reproduced · ✗ not reproduced · ? inconclusive · – no data; the rules and numbers are in the claims table.";
    m.header = {"claim"};
    for (const auto& c : rc.verdicts.configs) m.header.push_back(c);
    for (std::size_t i = 0; i < rc.verdicts.ids.size(); ++i) {
      std::vector<std::string> row{"`" + rc.verdicts.ids[i] + "`"};
      for (const auto& cell : rc.verdicts.cells[i]) row.push_back(verdict_mark(cell.verdict));
      m.rows.push_back(row);
    }
    md += "## The paper's claims, per configuration\n\n" + markdown_table(m);
  }
  md += "## About this report\n\n";
  for (const auto& s : rc.summary) md += s + "\n\n";
  md += rc.plots_note + (rc.plots_drawn ? " The plots are in report.html; the data of every figure is in its CSV files." : "") + "\n\n";

  md += "## Wall-band flow and side-wall drag\n\n" + rc.answer_note + "\n\n" + markdown_table(rc.answer);
  for (const auto& f : rc.figures) {
    if (f.id == "answer" && !f.panels.empty() && !f.panels[0].svg.empty()) md += "![" + f.title + "](answer_1.svg)\n\n";
    if (f.id == "answer") md += figure_body(f);
  }
  for (const auto& f : rc.figures)
    if (f.id == "fig4" && !f.panels.empty() && !f.panels[0].svg.empty())
      md += "![" + f.panels[0].title + "](fig4_1.svg)\n\n" + f.panels[0].title + " (Fig. 4, all configurations; the full figure below).\n\n";
  md += "## Configurations\n\n" + markdown_table(rc.configurations);
  md += "## Scene points\n\n" + markdown_table(rc.points);

  md += "## Contact-model headline table\n\n" + rc.contact_model_note + " Data: `contact_models.csv`.\n\n";
  for (const auto& t : rc.contact_model) md += markdown_table(t);

  md += "## Claims\n\n" + rc.claims_note + "\n\n";
  if (rc.claims_defined) md += markdown_table(rc.claims);

  for (const auto& f : rc.figures)
    if (f.id != "answer") md += "## " + f.title + "\n\n" + figure_body(f);
  md += "## " + rc.work_precision.figure.title + "\n\n";
  for (const auto& n : rc.work_precision.notes) md += n + "\n\n";
  md += figure_body(rc.work_precision.figure);
  if (!rc.work_precision.defaults_note.empty()) md += rc.work_precision.defaults_note + "\n\n";
  for (const auto& m : rc.stability) {
    md += "## Stability map\n\n";
    for (const auto& n : m.notes) md += n + "\n\n";
    md += "![stability map](" + m.svg_file + ")\n\n" + markdown_table(m.table);
  }

  md += "## Inputs\n\n" + markdown_table(rc.inputs);
  md += "## Skipped\n\n";
  md += rc.skipped.rows.empty() ? "None.\n\n" : markdown_table(rc.skipped);
  return md;
}

}  // namespace shaker::report
