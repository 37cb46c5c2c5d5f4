#include "report/html_report.h"

#include "study/claims/claims.h"

namespace shaker::report {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Replaces paired `mark` with <tag>...</tag> (an unpaired mark stays as text).
std::string pairs(const std::string& s, const std::string& mark, const std::string& tag) {
  std::string out;
  std::size_t i = 0;
  while (true) {
    auto a = s.find(mark, i);
    if (a == std::string::npos) break;
    auto b = s.find(mark, a + mark.size());
    if (b == std::string::npos) break;
    out += s.substr(i, a - i) + "<" + tag + ">" + s.substr(a + mark.size(), b - a - mark.size()) + "</" + tag + ">";
    i = b + mark.size();
  }
  return out + s.substr(i);
}

const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1400px; padding: 0 1em; color: #222; box-sizing: border-box; }
h1, h2, h3 { color: #123; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.85em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; vertical-align: top; text-align: left; }
th { background: #eef2f5; }
caption { caption-side: top; text-align: left; font-style: italic; padding: 0.3em 0; }
code { background: #f3f3f3; padding: 0 0.2em; }
.panels { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
.panel { border: 1px solid #ddd; padding: 0.3em; }
.panel svg { max-width: 100%; height: auto; }
.plot { overflow-x: auto; max-width: 100%; }
.skipped { color: #a40; font-style: italic; }
.note { color: #555; }
.lede { color: #444; margin-top: -0.5em; }
.first { display: flex; gap: 1.5em; align-items: flex-start; }
.findings { flex: 1 1 0; min-width: 0; }
.findings li { margin-bottom: 0.45em; line-height: 1.35; }
h1 { font-size: 1.6em; margin: 0.3em 0 0.5em; }
.first h2, #verdicts h2 { font-size: 1.2em; margin: 0.3em 0; }
.findings li { font-size: 0.95em; }
.headline { flex: 0 0 560px; }
.headline svg { width: 560px; height: auto; }
.headline .note { font-size: 0.78em; margin: 0; }
.matrix { font-size: 0.78em; margin-top: 0.2em; }
.matrix td, .matrix th { padding: 0.1em 0.4em; }
.matrix th { font-weight: normal; max-width: 8.5em; overflow-wrap: anywhere; line-height: 1.15; }
.matrix tr > th:first-child { max-width: none; white-space: nowrap; }
.matrix td { text-align: center; width: 6.5em; font-weight: bold; }
.v-yes { background: #9ecae1; }
.v-no { background: #f4a582; }
.v-open { background: #e0e0e0; }
.v-none { background: #fff; color: #999; }
details { border-top: 1px solid #ccd; margin: 0.2em 0; }
summary { cursor: pointer; }
summary h2 { display: inline; font-size: 1.15em; }
.wide { overflow-x: auto; max-width: 100%; }
td { max-width: 40em; }
)";

/// A figure after its heading: why it is empty, the panels, the caption, its data files and tables.
std::string figure_body(const Figure& f) {
  std::string h;
  if (!f.empty_reason.empty()) h += "<p class=\"skipped\">" + html_inline(f.empty_reason) + "</p>\n";
  if (!f.panels.empty()) {
    h += "<div class=\"panels\">\n";
    for (const auto& p : f.panels) {
      h += "<div class=\"panel\">";
      if (!p.svg.empty()) h += p.svg;
      else h += "<p>" + html_inline(p.title) + "</p><p class=\"skipped\">plot skipped: " + html_inline(p.skipped) + "</p>";
      h += "</div>\n";
    }
    h += "</div>\n";
  }
  if (f.empty_reason.empty() && !f.caption.empty()) h += "<p class=\"note\">" + html_inline(f.caption) + "</p>\n";
  if (!f.csv_files.empty()) {
    h += "<p class=\"note\">Data:";
    for (const auto& c : f.csv_files) h += " <code>" + html_inline(c) + "</code>";
    h += "</p>\n";
  }
  for (const auto& t : f.tables) h += "<div class=\"wide\">" + html_table(t) + "</div>";
  return h;
}

}  // namespace

std::string html_inline(const std::string& s) { return pairs(pairs(escape(s), "**", "strong"), "`", "code"); }

std::string html_table(const Table& t) {
  std::string h = "<table>\n";
  if (!t.caption.empty()) h += "<caption>" + html_inline(t.caption) + "</caption>\n";
  h += "<tr>";
  for (const auto& c : t.header) h += "<th>" + html_inline(c) + "</th>";
  h += "</tr>\n";
  for (const auto& r : t.rows) {
    h += "<tr>";
    for (std::size_t i = 0; i < t.header.size(); ++i) h += "<td>" + html_inline(i < r.size() ? r[i] : "") + "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

namespace {

/// A verdict matrix cell: the mark and word on the verdict's colour, the rule's numbers on hover.
std::string matrix_html(const VerdictMatrix& m) {
  std::string h = "<table class=\"matrix\">\n<tr><th>claim</th>";
  for (const auto& c : m.configs) {
    // "native/paper_linear (clamp_normal=true)": the model on top, the setting of a variant below.
    const auto paren = c.find(" (");
    std::string label = escape(c.substr(0, paren));
    if (auto slash = label.find('/'); slash != std::string::npos) label.insert(slash + 1, "<wbr>");
    if (paren != std::string::npos) {
      std::string v = escape(c.substr(paren + 2, c.size() - paren - 3));
      for (std::size_t at = v.find('_'); at != std::string::npos; at = v.find('_', at + 6)) v.insert(at + 1, "<wbr>");
      label += "<br><small>" + v + "</small>";
    }
    h += "<th>" + label + "</th>";
  }
  h += "</tr>\n";
  for (std::size_t i = 0; i < m.ids.size(); ++i) {
    h += "<tr><th title=\"" + escape(m.claims[i]) + "\"><code>" + escape(m.ids[i]) + "</code></th>";
    for (const auto& cell : m.cells[i])
      h += std::string("<td class=\"") + verdict_class(cell.verdict) + "\" title=\"" + escape(verdict_text(cell.verdict)) +
           (cell.detail.empty() ? "" : ": " + escape(cell.detail)) + "\">" + verdict_mark(cell.verdict) + "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n<p class=\"note\">✓ reproduced · ✗ not reproduced · ? inconclusive · – no data. Hover a cell for "
             "the rule's numbers, a claim for its text; the claims table below has both.</p>\n";
}

/// A folded section: its heading in the summary, the body inside.
std::string fold(const std::string& id, const std::string& title, const std::string& body) {
  return "<details id=\"" + id + "\"><summary><h2>" + html_inline(title) + "</h2></summary>\n" + body + "</details>\n";
}

}  // namespace

std::string html_report(const ReportContent& rc) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>shaker report</title>\n<style>";
  h += kStyle;
  h += "</style>\n</head>\n<body>\n<h1>Does the contact model change the convection?</h1>\n<p class=\"lede\">" +
       html_inline(rc.lede) + "</p>\n";
  // The first screen: the findings and the headline figure side by side, the verdict matrix below.
  h += "<div class=\"first\">\n<div id=\"findings\" class=\"findings\"><h2>Findings</h2>\n<ul>\n";
  for (const auto& f : rc.findings) h += "<li>" + html_inline(f) + "</li>\n";
  if (rc.findings.empty()) h += "<li>No finished runs to draw findings from.</li>\n";
  h += "</ul>\n</div>\n<div id=\"headline\" class=\"headline\">";
  for (const auto& f : rc.figures)
    if (f.id == "answer") {
      if (!f.panels.empty() && !f.panels[0].svg.empty()) h += f.panels[0].svg;
      else h += "<p class=\"skipped\">" + html_inline(f.empty_reason.empty() ? f.panels.empty() ? "" : f.panels[0].skipped : f.empty_reason) + "</p>";
      h += "<p class=\"note\">" + html_inline(f.caption) + "</p>";
    }
  h += "</div>\n</div>\n";
  if (!rc.verdicts.empty()) h += "<div id=\"verdicts\"><h2>The paper's claims, per configuration</h2>\n" + matrix_html(rc.verdicts) + "</div>\n";
  // Beside the answer, the Fig. 4 profiles of every configuration at the scene most of them ran
  // (the first panel of Fig. 4), its ids re-prefixed so that the page keeps each id once.
  for (const auto& f : rc.figures)
    if (f.id == "fig4" && !f.panels.empty() && !f.panels[0].svg.empty()) {
      std::string svg = f.panels[0].svg;
      for (std::size_t at = svg.find("f4t"); at != std::string::npos; at = svg.find("f4t", at + 3)) svg[at + 2] = 'h';
      h += "<h2>The asymmetric drag (Fig. 4)</h2>\n<p>" + html_inline(f.panels[0].title) +
           ", all configurations (the full figure below):</p>\n<div class=\"panels\"><div class=\"panel\">" + svg +
           "</div></div>\n";
    }

  // Everything else, folded.
  std::string about;
  for (const auto& s : rc.summary) about += "<p>" + html_inline(s) + "</p>\n";
  about += "<p class=\"note\">" + html_inline(rc.plots_note) + "</p>\n";
  h += fold("about", "About this report: inputs, seeds and intervals", about);
  h += fold("answer", "Wall-band flow and side-wall drag, per configuration and scene point",
            "<p>" + html_inline(rc.answer_note) + "</p>\n<div class=\"wide\">" + html_table(rc.answer) + "</div>");
  h += fold("claims", "Claims: the rules and the numbers behind each verdict",
            "<p>" + html_inline(rc.claims_note) + "</p>\n" +
                (rc.claims_defined ? "<div class=\"wide\">" + html_table(rc.claims) + "</div>" : std::string()));
  std::string cm = "<p>" + html_inline(rc.contact_model_note) + " Data: <code>contact_models.csv</code>.</p>\n";
  for (const auto& t : rc.contact_model) cm += "<div class=\"wide\">" + html_table(t) + "</div>";
  h += fold("contact-models", "Contact models side by side, per scene point", cm);
  for (const auto& f : rc.figures)
    if (f.id != "answer") h += fold(f.id, f.title, figure_body(f));
  const Figure& wp = rc.work_precision.figure;
  std::string wpb;
  for (const auto& n : rc.work_precision.notes) wpb += "<p>" + html_inline(n) + "</p>\n";
  wpb += figure_body(wp);
  if (!rc.work_precision.defaults_note.empty()) wpb += "<p>" + html_inline(rc.work_precision.defaults_note) + "</p>\n";
  h += fold(wp.id, wp.title, wpb);
  for (const auto& m : rc.stability) {
    std::string sb;
    for (const auto& n : m.notes) sb += "<p>" + html_inline(n) + "</p>\n";
    sb += "<div class=\"plot\">" + m.svg + "</div>\n<div class=\"wide\">" + html_table(m.table) + "</div>";
    h += fold("stability", "Stability map", sb);
  }
  h += fold("configurations", "Configurations", html_table(rc.configurations));
  h += fold("points", "Scene points", "<div class=\"wide\">" + html_table(rc.points) + "</div>");
  h += fold("inputs", "Inputs", "<div class=\"wide\">" + html_table(rc.inputs) + "</div>");
  h += fold("skipped", "Skipped", rc.skipped.rows.empty() ? std::string("<p>None.</p>\n") : "<div class=\"wide\">" + html_table(rc.skipped) + "</div>");
  return h + "</body>\n</html>\n";
}

}  // namespace shaker::report
