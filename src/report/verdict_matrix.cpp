#include "report/verdict_matrix.h"

namespace shaker::report {

VerdictMatrix verdict_matrix(const ResultSet& rs, const ClaimVerdicts& v) {
  VerdictMatrix m;
  if (!v.file.found) return m;
  for (const auto& c : rs.configs) m.configs.push_back(c.label);
  for (std::size_t i = 0; i < v.file.rows.size(); ++i) {
    m.ids.push_back(v.file.rows[i].id);
    m.claims.push_back(v.file.rows[i].claim);
    std::vector<VerdictCell> row;
    for (const auto& r : v.by_claim[i]) row.push_back({r.verdict, r.detail});
    m.cells.push_back(row);
  }
  return m;
}

const char* verdict_mark(Verdict v) {
  switch (v) {
    case Verdict::Reproduced: return "✓";
    case Verdict::NotReproduced: return "✗";
    case Verdict::Inconclusive: return "?";
    default: return "–";
  }
}

const char* verdict_class(Verdict v) {
  switch (v) {
    case Verdict::Reproduced: return "v-yes";
    case Verdict::NotReproduced: return "v-no";
    case Verdict::Inconclusive: return "v-open";
    default: return "v-none";
  }
}

}  // namespace shaker::report
