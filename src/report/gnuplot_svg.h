#pragma once
// Plots as inline SVG, drawn by gnuplot (`set terminal svg`). The report must render without it:
// when gnuplot is missing or fails, `render` returns nothing and the caller says the plot was skipped.
// SHAKER_GNUPLOT names the executable (empty or a missing file: no gnuplot), default "gnuplot";
// SHAKER_GNUPLOT_KEEP=DIR keeps every plot's script and data files under DIR.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shaker::report {

class Gnuplot {
 public:
  /// Finds gnuplot and checks that it starts (`gnuplot --version`).
  static Gnuplot detect();
  bool available() const { return available_; }
  const std::string& version() const { return version_; }
  const std::string& why_not() const { return why_not_; }

  /// Runs `script` (without terminal/output lines) in a fresh temporary directory holding `data`
  /// (file name, content) and returns the SVG ready to inline (see inline_svg), or nullopt with `error`.
  std::optional<std::string> render(const std::string& script, const std::vector<std::pair<std::string, std::string>>& data,
                                    int width_px, int height_px, std::string* error) const;

 private:
  bool available_ = false;
  std::string exe_, version_, why_not_;
  mutable int count_ = 0;
};

/// An inlined plot made a file of its own again (the namespaces the HTML copy drops), so the README
/// and other documents can show it as an image.
std::string standalone_svg(const std::string& inlined);

/// Makes gnuplot's SVG document embeddable in HTML: drops the XML declaration and the namespace
/// URLs (inline SVG in HTML needs neither, and the report must not reference any http(s) address),
/// and prefixes every id (and its #references) with `prefix`, because gnuplot gives every plot the
/// same ids (gpPt0, gnuplot_canvas, ...) and duplicated ids in one page are invalid.
std::string inline_svg(const std::string& svg, const std::string& prefix);

/// Quotes a string for a gnuplot single-quoted literal (titles, labels).
std::string gp_quote(const std::string& s);

}  // namespace shaker::report
