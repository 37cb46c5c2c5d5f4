// The report as a user sees it: the page made from the committed results, rendered in headless
// Chromium at 1400 x 1000. It fails on a script or resource error, on an SVG of zero size, on
// anything wider than 1400 px, and when the first screen lacks the findings, the headline figure or
// the verdict matrix; it writes that first screen to report-first-screen.png in the working
// directory. Skipped, saying so, where Chromium is not installed (scripts/setup.sh installs it).

#include <cstdlib>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

std::string chromium() {
  for (const char* c : {"chromium", "chromium-browser", "google-chrome"})
    if (test::run_command(std::string("command -v ") + c + " >/dev/null").exit_code == 0) return c;
  return "";
}

// Collects errors before the page's own content runs, and measures the page after it.
const char* kHeadProbe = R"(<script>window.__errors = [];
window.addEventListener('error', e => window.__errors.push(e.message || ('resource ' + (e.target && (e.target.src || e.target.href)))), true);
const __consoleError = console.error; console.error = (...a) => { window.__errors.push(a.join(' ')); __consoleError(...a); };
</script>)";
const char* kBodyProbe = R"(<script>
(function () {
  const top = id => { const e = document.getElementById(id); return e ? e.getBoundingClientRect().top : -1; };
  const svgs = Array.from(document.querySelectorAll('svg'));
  const zero = svgs.filter(s => { const r = s.getBoundingClientRect(); return r.width === 0 || r.height === 0; })
                   .filter(s => !s.closest('details:not([open])'));
  const head = document.querySelector('#headline svg');
  const matrix = document.querySelector('#verdicts table');
  const wide = Array.from(document.body.querySelectorAll('*')).filter(e => e.getBoundingClientRect().right > 1400 && !e.closest('.wide, .plot') &&
                 !(e.parentElement && e.parentElement.getBoundingClientRect().right > 1400))
                 .slice(0, 5).map(e => e.tagName + '.' + e.className + '#' + e.id + ' in ' + (e.closest('details') || {}).id);
  const out = { wide: wide, errors: window.__errors, svgs: svgs.length, zero_size: zero.length,
                width: document.documentElement.scrollWidth, findings: top('findings'),
                headline_bottom: head ? head.getBoundingClientRect().bottom : -1,
                matrix_top: matrix ? matrix.getBoundingClientRect().top : -1 };
  const pre = document.createElement('pre'); pre.id = 'probe'; pre.textContent = 'PROBE' + JSON.stringify(out) + 'EBORP';
  document.body.appendChild(pre);
})();
</script>)";

TEST(ReportBrowser, TheFirstScreenAnswersAndNothingIsBrokenOrTooWide) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "Chromium is not installed (apt-get install chromium; scripts/setup.sh does it)";
  test::TempDir dir;
  const auto src = test::source_dir();
  auto r = test::run_shaker("report '" + (src / "results/experiments").string() + "' '" + (src / "results/baseline").string() +
                            "' '" + (src / "results/stability").string() + "' --out '" + (dir / "report").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string page = test::read_text(dir / "report" / "report.html");
  ASSERT_FALSE(page.empty());
  // Every SVG must have a size also when its section is open: open every fold for the probe.
  std::string probed = std::regex_replace(page, std::regex("<details "), "<details open ");
  probed.replace(probed.find("</head>"), 7, std::string(kHeadProbe) + "</head>");
  probed.replace(probed.rfind("</body>"), 7, std::string(kBodyProbe) + "</body>");
  std::ofstream(dir / "report" / "probe.html") << probed;
  const std::string flags = " --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,1000 ";
  auto dom = test::run_command(browser + flags + "--dump-dom 'file://" + (dir / "report" / "probe.html").string() + "'");
  const auto a = dom.output.find("PROBE{"), b = dom.output.find("}EBORP");
  ASSERT_TRUE(a != std::string::npos && b != std::string::npos) << dom.output.substr(0, 3000);
  std::string text = dom.output.substr(a + 5, b + 1 - a - 5);
  for (auto [from, to] : {std::pair{"&quot;", "\""}, std::pair{"&amp;", "&"}, std::pair{"&lt;", "<"}, std::pair{"&gt;", ">"}})
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) text.replace(at, std::string(from).size(), to);
  const auto probe = nlohmann::json::parse(text);
  EXPECT_TRUE(probe["errors"].empty()) << probe["errors"].dump();
  EXPECT_GT(probe["svgs"].get<int>(), 10);
  EXPECT_EQ(probe["zero_size"].get<int>(), 0);
  EXPECT_LE(probe["width"].get<double>(), 1400) << "the page is wider than the window: " << probe["wide"].dump();
  // The first screen: findings, the whole headline figure and the start of the verdict matrix.
  EXPECT_GE(probe["findings"].get<double>(), 0);
  EXPECT_LT(probe["findings"].get<double>(), 300);
  EXPECT_GT(probe["headline_bottom"].get<double>(), 0);
  EXPECT_LT(probe["headline_bottom"].get<double>(), 1000);
  EXPECT_GT(probe["matrix_top"].get<double>(), 0);
  EXPECT_LT(probe["matrix_top"].get<double>(), 900);
  // The screenshot of the page as published (folds closed), for people to look at.
  const auto shot = std::filesystem::current_path() / "report-first-screen.png";
  auto s = test::run_command(browser + flags + "--screenshot='" + shot.string() + "' 'file://" +
                             (dir / "report" / "report.html").string() + "'");
  EXPECT_TRUE(std::filesystem::exists(shot)) << s.output;
}

}  // namespace
}  // namespace shaker
