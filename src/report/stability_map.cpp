#include "report/stability_map.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "util/number_format.h"

namespace shaker::report {

namespace {

const char* colour(const std::string& cls) {
  if (cls == "stable") return "#4caf50";
  if (cls == "refused") return "#64b5f6";
  if (cls == "stopped") return "#ffb74d";
  if (cls == "flagged") return "#ba68c8";
  return "#e53935";  // silently wrong
}

std::string label(const std::string& cls) { return cls == "silently_wrong" ? "silently wrong" : cls; }

std::string escape_xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

}  // namespace

nlohmann::json stability_counts(const nlohmann::json& records) {
  nlohmann::json c = {{"stable", 0}, {"refused", 0}, {"stopped", 0}, {"flagged", 0}, {"silently_wrong", 0}};
  for (const auto& r : records) c[r["verdict"]["class"].get<std::string>()] = c.value(r["verdict"]["class"].get<std::string>(), 0) + 1;
  return c;
}

Table stability_table(const nlohmann::json& records) {
  Table t;
  t.header = {"backend", "axis", "value", "seeds", "class", "what the oracles or guards said", "run time (s)"};
  for (const auto& r : records) {
    const auto& c = r["case"];
    const std::string time = format_number(r.value("wall_time_s", 0.0), "%.1f");
    t.rows.push_back({c["backend"].get<std::string>(), c["axis"].get<std::string>(), c["value"].get<std::string>(),
                      std::to_string(c.value("replicates", 1)), label(r["verdict"]["class"]), r["verdict"]["summary"].get<std::string>(), time});
  }
  return t;
}

std::string stability_csv(const nlohmann::json& records) {
  Csv csv({"name", "backend", "axis", "value", "allow_unstable", "half_step", "replicates", "class", "summary", "wall_time_s"});
  for (const auto& r : records) {
    const auto& c = r["case"];
    csv.row({c["name"].get<std::string>(), c["backend"].get<std::string>(), c["axis"].get<std::string>(),
             c["value"].get<std::string>(), c.value("allow_unstable", false) ? "1" : "0", c.value("half_step", true) ? "1" : "0",
             std::to_string(c.value("replicates", 1)), r["verdict"]["class"].get<std::string>(), r["verdict"]["summary"].get<std::string>(),
             std::to_string(r.value("wall_time_s", 0.0))});
  }
  return csv.str();
}

std::string stability_counts_text(const nlohmann::json& records) {
  const nlohmann::json c = stability_counts(records);
  return std::to_string(records.size()) + " case(s): " + std::to_string(c["stable"].get<int>()) + " stable, " +
         std::to_string(c["refused"].get<int>()) + " refused, " + std::to_string(c["stopped"].get<int>()) + " stopped, " + std::to_string(c["flagged"].get<int>()) + " flagged, " +
         std::to_string(c["silently_wrong"].get<int>()) + " silently wrong";
}

std::string stability_map_svg(const nlohmann::json& records) {
  // Rows in order of first appearance of (backend, axis); cells in spec order within a row.
  std::vector<std::string> rows;
  std::map<std::string, std::vector<const nlohmann::json*>> cells;
  for (const auto& r : records) {
    std::string key = r["case"]["backend"].get<std::string>() + ": " + r["case"]["axis"].get<std::string>();
    if (!cells.count(key)) rows.push_back(key);
    cells[key].push_back(&r);
  }
  std::size_t cols = 1;
  for (const auto& [k, v] : cells) cols = std::max(cols, v.size());
  const int label_w = 300, cw = 92, ch = 30, top = 30, legend_h = 40;
  const int width = label_w + static_cast<int>(cols) * cw + 10;
  const int height = top + static_cast<int>(rows.size()) * ch + legend_h;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o << "<text x=\"4\" y=\"18\" font-size=\"13\">Stability map: class of each case (oracles independent of the backend's guards)</text>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int y = top + static_cast<int>(i) * ch;
    o << "<text x=\"4\" y=\"" << y + 19 << "\">" << escape_xml(rows[i]) << "</text>\n";
    const auto& v = cells[rows[i]];
    for (std::size_t k = 0; k < v.size(); ++k) {
      const auto& r = *v[k];
      const std::string cls = r["verdict"]["class"];
      const int x = label_w + static_cast<int>(k) * cw;
      o << "<rect x=\"" << x << "\" y=\"" << y + 2 << "\" width=\"" << cw - 4 << "\" height=\"" << ch - 4 << "\" fill=\""
        << colour(cls) << "\"><title>" << escape_xml(r["case"]["name"].get<std::string>() + ": " + label(cls) + " - " +
                                                     r["verdict"]["summary"].get<std::string>())
        << "</title></rect>\n";
      o << "<text x=\"" << x + (cw - 4) / 2 << "\" y=\"" << y + 19 << "\" text-anchor=\"middle\">"
        << escape_xml(r["case"]["value"].get<std::string>()) << "</text>\n";
    }
  }
  const int ly = top + static_cast<int>(rows.size()) * ch + 12;
  int lx = 4;
  for (const char* cls : {"stable", "refused", "stopped", "flagged", "silently_wrong"}) {
    o << "<rect x=\"" << lx << "\" y=\"" << ly << "\" width=\"14\" height=\"14\" fill=\"" << colour(cls) << "\"/>";
    o << "<text x=\"" << lx + 18 << "\" y=\"" << ly + 12 << "\">" << label(cls) << "</text>\n";
    lx += 130;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace shaker::report
