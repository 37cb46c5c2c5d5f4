#include "study/claims/claims.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "study/claims/claim_evaluators.h"
#include "results/format.h"

namespace shaker::report {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Splits a table row. `strict`: a '|' separates cells only at the ends of the row or with blanks on
/// both sides, so the absolute-value bars the claims use inside cells ("50 % of |value|") stay text.
std::vector<std::string> split_row(const std::string& line, bool strict) {
  std::string s = trim(line);
  if (!s.empty() && s.front() == '|') s.erase(0, 1);
  if (!s.empty() && s.back() == '|' && (s.size() < 2 || s[s.size() - 2] != '\\')) s.pop_back();
  std::vector<std::string> cells;
  std::string cur;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|') {
      cur += '|';
      ++i;
      continue;
    }
    if (s[i] == '|') {
      const bool blank_before = i == 0 || s[i - 1] == ' ' || s[i - 1] == '\t';
      const bool blank_after = i + 1 == s.size() || s[i + 1] == ' ' || s[i + 1] == '\t';
      if (!strict || (blank_before && blank_after)) {
        cells.push_back(trim(cur));
        cur.clear();
        continue;
      }
    }
    cur += s[i];
  }
  cells.push_back(trim(cur));
  return cells;
}

bool is_separator(const std::string& line) {
  const std::string s = trim(line);
  return !s.empty() && s.find('-') != std::string::npos && s.find_first_not_of("|:- \t") == std::string::npos;
}

std::string strip_code(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
  return trim(s);
}

}  // namespace

ClaimsFile parse_claims(const std::string& markdown) {
  ClaimsFile f;
  f.found = true;
  std::vector<std::string> lines;
  std::istringstream in(markdown);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (trim(lines[i]).rfind('|', 0) != 0) continue;
    auto head = split_row(lines[i], false);
    int col[4] = {-1, -1, -1, -1};
    const char* names[4] = {"id", "claim", "rule", "resolution"};
    for (std::size_t k = 0; k < head.size(); ++k)
      for (int n = 0; n < 4; ++n)
        if (lower(head[k]) == names[n]) col[n] = static_cast<int>(k);
    if (std::count(col, col + 4, -1) > 0) continue;
    std::size_t j = i + 1;
    if (j < lines.size() && is_separator(lines[j])) ++j;
    for (; j < lines.size() && trim(lines[j]).rfind('|', 0) == 0; ++j) {
      auto cells = split_row(lines[j], true);
      if (cells.size() != head.size()) {
        auto loose = split_row(lines[j], false);
        if (loose.size() == head.size()) cells = loose;
      }
      auto cell = [&](int n) { return col[n] < static_cast<int>(cells.size()) ? cells[static_cast<std::size_t>(col[n])] : ""; };
      ClaimRow r{strip_code(cell(0)), cell(1), cell(2), cell(3)};
      if (!r.id.empty()) f.rows.push_back(r);
    }
    return f;
  }
  f.error = "no table with the columns id | claim | rule | resolution";
  return f;
}

ClaimsFile read_claims(const fs::path& file) {
  ClaimsFile f;
  f.path = file;
  std::error_code ec;
  if (file.empty() || !fs::is_regular_file(file, ec)) return f;
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  f = parse_claims(s.str());
  f.path = file;
  return f;
}

fs::path locate_claims(const std::vector<fs::path>& inputs) {
  if (const char* env = std::getenv("SHAKER_CLAIMS_FILE")) return env;
  std::vector<fs::path> starts;
  std::error_code ec;
  starts.push_back(fs::current_path(ec));
  for (const auto& i : inputs) starts.push_back(fs::absolute(i, ec));
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) starts.push_back(exe.parent_path());
  for (fs::path d : starts) {
    for (; !d.empty(); d = d.parent_path()) {
      if (fs::is_regular_file(d / "docs" / "claims.md", ec)) return d / "docs" / "claims.md";
      if (d == d.parent_path()) break;
    }
  }
  return {};
}

const char* verdict_text(Verdict v) {
  switch (v) {
    case Verdict::Reproduced: return "reproduced";
    case Verdict::NotReproduced: return "not reproduced";
    case Verdict::Inconclusive: return "inconclusive";
    case Verdict::NoData: return "no data";
    case Verdict::NoEvaluator: return "no evaluator";
  }
  return "?";
}

ClaimVerdicts evaluate_claims(const ResultSet& rs, const ClaimsFile& claims) {
  ClaimVerdicts v;
  v.file = claims;
  const auto& table = claim_evaluators();
  for (const auto& row : claims.rows) {
    std::vector<ClaimResult> per;
    auto it = table.find(row.id);
    for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c) {
      if (it == table.end()) {
        per.push_back({Verdict::NoEvaluator, "no evaluator for this id"});
        continue;
      }
      std::vector<ClaimItem> items;
      ClaimContext ctx{rs, row, c, items};
      ClaimResult r = it->second(ctx);
      // Coverage floor (docs/claims.md): a verdict needs >= kMinVerdictCycles measured cycles per
      // seed in every item behind it; a short run (the quick tier) gives numbers, not verdicts.
      bool short_run = false;
      for (auto& item : items) {
        item.claim = row.id;
        item.config = rs.configs[static_cast<std::size_t>(c)].label;
        const bool decided = item.verdict == Verdict::Reproduced || item.verdict == Verdict::NotReproduced;
        if (decided && item.value.cycles > 0 && item.value.cycles < kMinVerdictCycles * std::max(item.value.seeds, 1)) {
          item.verdict = Verdict::Inconclusive;
          item.note += std::string(item.note.empty() ? "" : "; ") + "fewer than " + std::to_string(kMinVerdictCycles) +
                       " measured cycles per seed: no verdict";
          short_run = true;
        }
        v.items.push_back(item);
      }
      if (short_run && (r.verdict == Verdict::Reproduced || r.verdict == Verdict::NotReproduced))
        r = {Verdict::Inconclusive, "fewer than " + std::to_string(kMinVerdictCycles) +
                                        " measured cycles per seed behind it (quick tier): no verdict"};
      per.push_back(r);
    }
    v.by_claim.push_back(per);
  }
  return v;
}

Table claims_table(const ResultSet& rs, const ClaimVerdicts& v) {
  Table t;
  t.header = {"id", "claim", "rule", "resolution"};
  for (const auto& c : rs.configs) t.header.push_back(c.label);
  for (std::size_t i = 0; i < v.file.rows.size(); ++i) {
    const auto& r = v.file.rows[i];
    std::vector<std::string> row{r.id, r.claim, r.rule, r.resolution};
    for (const auto& res : v.by_claim[i])
      row.push_back(std::string("**") + verdict_text(res.verdict) + "**" + (res.detail.empty() ? "" : ": " + res.detail));
    t.rows.push_back(row);
  }
  return t;
}

std::string claims_csv(const ClaimVerdicts& v) {
  Csv csv({"claim", "configuration", "point", "item", "value", "lo", "hi", "seeds", "cycles", "verdict", "scope", "note"});
  for (const auto& i : v.items) {
    csv.row({i.claim, i.config, i.point, i.item, csv_num(i.value.value), csv_num(i.value.lo), csv_num(i.value.hi), std::to_string(i.value.seeds),
             csv_num(i.value.cycles), verdict_text(i.verdict), i.extension ? "extension" : "named scene", i.note});
  }
  return csv.str();
}

}  // namespace shaker::report
