#include "report/html_report.h"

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
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1400px; padding: 0 1em; color: #222; }
h1, h2, h3 { color: #123; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.85em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; vertical-align: top; text-align: left; }
th { background: #eef2f5; }
caption { caption-side: top; text-align: left; font-style: italic; padding: 0.3em 0; }
code { background: #f3f3f3; padding: 0 0.2em; }
.panels { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
.panel { border: 1px solid #ddd; padding: 0.3em; }
.panel svg { max-width: 100%; height: auto; }
.skipped { color: #a40; font-style: italic; }
.note { color: #555; }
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
  for (const auto& t : f.tables) h += html_table(t);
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

std::string html_report(const ReportContent& rc) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>shaker report</title>\n<style>";
  h += kStyle;
  h += "</style>\n</head>\n<body>\n<h1>shaker report</h1>\n";
  for (const auto& s : rc.summary) h += "<p>" + html_inline(s) + "</p>\n";
  h += "<h2 id=\"answer\">Wall-band flow and side-wall drag</h2>\n<p>" + html_inline(rc.answer_note) + "</p>\n" +
       html_table(rc.answer);
  for (const auto& f : rc.figures)
    if (f.id == "answer") h += figure_body(f);
  // Beside the answer, the Fig. 4 profiles of every configuration at the scene most of them ran
  // (the first panel of Fig. 4), its ids re-prefixed so that the page keeps each id once.
  for (const auto& f : rc.figures)
    if (f.id == "fig4" && !f.panels.empty() && !f.panels[0].svg.empty()) {
      std::string svg = f.panels[0].svg;
      for (std::size_t at = svg.find("f4t"); at != std::string::npos; at = svg.find("f4t", at + 3)) svg[at + 2] = 'h';
      h += "<p>" + html_inline(f.panels[0].title) + " (Fig. 4, all configurations; the full figure below):</p>\n"
           "<div class=\"panels\"><div class=\"panel\">" + svg + "</div></div>\n";
    }
  h += "<p class=\"note\">" + html_inline(rc.plots_note) + "</p>\n";
  h += "<p>Sections: <a href=\"#configurations\">configurations</a> · <a href=\"#points\">scene points</a> · "
       "<a href=\"#contact-models\">contact-model table</a> · <a href=\"#claims\">claims</a>";
  for (const auto& f : rc.figures)
    if (f.id != "answer") h += " · <a href=\"#" + f.id + "\">" + html_inline(f.title.substr(0, f.title.find(':'))) + "</a>";
  h += " · <a href=\"#" + rc.work_precision.figure.id + "\">work-precision</a>";
  if (!rc.stability.empty()) h += " · <a href=\"#stability\">stability map</a>";
  h += " · <a href=\"#inputs\">inputs</a></p>\n";

  h += "<h2 id=\"configurations\">Configurations</h2>\n" + html_table(rc.configurations);
  h += "<h2 id=\"points\">Scene points</h2>\n" + html_table(rc.points);
  h += "<h2 id=\"contact-models\">Contact-model headline table</h2>\n<p>" + html_inline(rc.contact_model_note) +
       " Data: <code>contact_models.csv</code>.</p>\n";
  for (const auto& t : rc.contact_model) h += html_table(t);
  h += "<h2 id=\"claims\">Claims</h2>\n<p>" + html_inline(rc.claims_note) + "</p>\n";
  if (rc.claims_defined) h += html_table(rc.claims);

  for (const auto& f : rc.figures)
    if (f.id != "answer") h += "<h2 id=\"" + f.id + "\">" + html_inline(f.title) + "</h2>\n" + figure_body(f);
  const Figure& wp = rc.work_precision.figure;
  h += "<h2 id=\"" + wp.id + "\">" + html_inline(wp.title) + "</h2>\n";
  for (const auto& n : rc.work_precision.notes) h += "<p>" + html_inline(n) + "</p>\n";
  h += figure_body(wp);
  if (!rc.work_precision.defaults_note.empty()) h += "<p>" + html_inline(rc.work_precision.defaults_note) + "</p>\n";
  for (const auto& m : rc.stability) {
    h += "<h2 id=\"stability\">Stability map</h2>\n";
    for (const auto& n : m.notes) h += "<p>" + html_inline(n) + "</p>\n";
    h += "<div class=\"plot\">" + m.svg + "</div>\n" + html_table(m.table);
  }
  h += "<h2 id=\"inputs\">Inputs</h2>\n" + html_table(rc.inputs);
  h += "<h2>Skipped</h2>\n" + (rc.skipped.rows.empty() ? std::string("<p>None.</p>\n") : html_table(rc.skipped));
  return h + "</body>\n</html>\n";
}

}  // namespace shaker::report
