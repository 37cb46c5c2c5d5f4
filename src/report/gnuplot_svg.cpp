#include "report/gnuplot_svg.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <map>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace shaker::report {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs a shell command, returns (exit status, stdout+stderr).
std::pair<int, std::string> capture(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {-1, ""};
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::string read_all(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

Gnuplot Gnuplot::detect() {
  Gnuplot g;
  const char* env = std::getenv("SHAKER_GNUPLOT");
  g.exe_ = env ? env : "gnuplot";
  if (g.exe_.empty()) {
    g.why_not_ = "SHAKER_GNUPLOT is empty";
    return g;
  }
  auto [rc, out] = capture(shell_quote(g.exe_) + " --version");
  if (rc != 0 || out.find("gnuplot") == std::string::npos) {
    g.why_not_ = "gnuplot not found (\"" + g.exe_ + " --version\" failed)";
    return g;
  }
  g.available_ = true;
  g.version_ = out.substr(0, out.find('\n'));
  return g;
}

std::optional<std::string> Gnuplot::render(const std::string& script,
                                           const std::vector<std::pair<std::string, std::string>>& data, int width_px,
                                           int height_px, std::string* error) const {
  if (!available_) {
    if (error) *error = why_not_;
    return std::nullopt;
  }
  std::random_device rd;
  // SHAKER_GNUPLOT_KEEP=DIR keeps each plot's script and data there (to inspect or restyle a plot).
  const char* keep = std::getenv("SHAKER_GNUPLOT_KEEP");
  const fs::path base = keep && *keep ? fs::path(keep) : fs::temp_directory_path();
  const fs::path dir = base / ("shaker_report_gp_" + std::to_string(rd()) + "_" + std::to_string(count_++));
  fs::create_directories(dir);
  for (const auto& [name, text] : data) std::ofstream(dir / name) << text;
  std::ostringstream s;
  // noenhanced: labels are literal (configuration names contain '_', which would become subscripts).
  s << "set terminal svg size " << width_px << "," << height_px << " fixed noenhanced font 'sans,11'\n"
    << "set output 'plot.svg'\n"
    << script << "\nunset output\n";
  std::ofstream(dir / "plot.gp") << s.str();
  auto [rc, out] = capture("cd " + shell_quote(dir.string()) + " && " + shell_quote(exe_) + " plot.gp");
  std::optional<std::string> svg;
  if (rc == 0 && fs::exists(dir / "plot.svg")) {
    std::string text = read_all(dir / "plot.svg");
    if (text.find("<svg") != std::string::npos) svg = text;
  }
  if (!svg && error) *error = "gnuplot failed (exit " + std::to_string(rc) + "): " + out.substr(0, 400);
  std::error_code ec;
  if (!(keep && *keep)) fs::remove_all(dir, ec);
  return svg;
}

std::string inline_svg(const std::string& svg, const std::string& prefix) {
  std::string s = svg;
  const auto start = s.find("<svg");
  if (start != std::string::npos) s = s.substr(start);  // drops <?xml ...?> and any DOCTYPE
  static const std::regex xmlns(R"re(\s+xmlns(:\w+)?\s*=\s*("[^"]*"|'[^']*'))re");
  s = std::regex_replace(s, xmlns, "");
  static const std::regex id(R"re(\bid=(["']))re");
  s = std::regex_replace(s, id, "id=$1" + prefix);
  static const std::regex href(R"re(href=(["'])#)re");
  s = std::regex_replace(s, href, "href=$1#" + prefix);
  static const std::regex url(R"re(url\(#)re");
  s = std::regex_replace(s, url, "url(#" + prefix);
  // Any remaining absolute address (none in gnuplot 5 output) is neutralised rather than linked.
  static const std::regex http(R"re(https?://)re");
  s = std::regex_replace(s, http, "");
  // gnuplot writes some group ids twice (an error-bar plot's bars and points, "gnuplot_plot_N"); no
  // href points at those, so a repeat gets a suffix and every id of the page stays unique.
  static const std::regex any_id(R"re(\bid=(["'])([^"']*)\1)re");
  std::map<std::string, int> seen;
  std::string out;
  auto last = s.cbegin();
  for (std::sregex_iterator it(s.begin(), s.end(), any_id), end; it != end; ++it) {
    const std::smatch& m = *it;
    out.append(last, m[0].first);
    const std::string name = m[2].str();
    const int n = seen[name]++;
    out += "id=" + m[1].str() + name + (n ? "_" + std::to_string(n + 1) : "") + m[1].str();
    last = m[0].second;
  }
  out.append(last, s.cend());
  return out;
}

std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string standalone_svg(const std::string& inlined) {
  std::string s = inlined;
  const auto at = s.find("<svg");
  if (at == std::string::npos) return s;
  s.insert(at + 4, " xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\"");
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n" + s.substr(at);
}

}  // namespace shaker::report
